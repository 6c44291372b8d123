// The dashboard's plot geometry (services/argusd/web/plot.js), in Node without a browser: the
// pure layout that renderResidualPlot() draws. Needs no node_modules.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import {
  formatSigma, layoutResidualPlot, niceStep, norm3, parseUtc, timeTicks, verdictClass, yAxis,
} from '../../services/argusd/web/plot.js';

const HOUR_MS = 3600e3;

function residual(epoch, distance, threshold = 4.5, verdict = 'consistent') {
  return {
    epoch, previous_epoch: epoch, comparison: 'track', test: 'mahalanobis',
    distance_sigma: distance, threshold_sigma: threshold, verdict,
  };
}

test('parseUtc reads DESIGN.md\'s UTC strings to the microsecond', () => {
  assert.equal(parseUtc('2026-03-01T12:00:00Z'), Date.UTC(2026, 2, 1, 12));
  assert.equal(parseUtc('2026-03-01T12:00:00.000000Z'), Date.UTC(2026, 2, 1, 12));
  assert.ok(Math.abs(parseUtc('2026-03-01T12:00:00.123456Z') - (Date.UTC(2026, 2, 1, 12) + 123.456)) < 1e-6);
  // A leap second lands on the next minute's start (2016-12-31T23:59:60Z, IERS Bulletin C 52).
  assert.equal(parseUtc('2016-12-31T23:59:60Z'), Date.UTC(2017, 0, 1));
  assert.ok(Number.isNaN(parseUtc('2026-03-01 12:00:00')));
  assert.ok(Number.isNaN(parseUtc(null)));
});

test('log axis: whole decades around the data and the threshold', () => {
  const axis = yAxis([0.5, 3, 250, 4.5], true);
  assert.equal(axis.min, 0.1);
  assert.equal(axis.max, 1000);
  assert.deepEqual(axis.ticks.map((t) => t.label), ['0.1', '1', '10', '100', '1000']);
  // Zero, negative and infinite distances do not stretch the axis.
  assert.deepEqual(yAxis([0, -1, Infinity, 2], true).ticks.map((t) => t.label), ['1', '10']);
  // Many decades: every other decade labelled, at most 9 ticks.
  const wide = yAxis([1e-3, 1e9], true);
  assert.ok(wide.ticks.length <= 9, wide.ticks.map((t) => t.label).join(' '));
  assert.ok(wide.min <= 1e-3 && wide.max >= 1e9);
});

test('linear axis: from 0 to a nice bound above the largest value', () => {
  const axis = yAxis([3.2, 17.9, 4.5], false);
  assert.equal(axis.min, 0);
  assert.ok(axis.max >= 17.9 * 1.05);
  assert.equal(axis.ticks[0].label, '0');
  assert.equal(axis.ticks.at(-1).value, axis.max);
  const step = axis.ticks[1].value - axis.ticks[0].value;
  assert.ok([1, 2, 5].includes(step / 10 ** Math.floor(Math.log10(step))), `step ${step}`);
  assert.deepEqual(yAxis([0.9], false).ticks.map((t) => t.label), ['0.0', '0.2', '0.4', '0.6', '0.8', '1.0']);
  assert.equal(niceStep(17, 5), 5);
  assert.equal(niceStep(0.9, 5), 0.2);
});

test('time ticks fall on UTC multiples of a step that gives at most 7 ticks', () => {
  const t0 = Date.UTC(2026, 2, 1, 0);
  const t1 = Date.UTC(2026, 2, 4, 0);
  const ticks = timeTicks(t0, t1);
  assert.ok(ticks.length >= 3 && ticks.length <= 7, String(ticks.length));
  const step = ticks[1].value - ticks[0].value;
  assert.equal(step, 12 * HOUR_MS);
  for (const tick of ticks) {
    assert.equal(tick.value % step, 0);
  }
  assert.equal(ticks[0].label, '03-01 00:00');
  assert.equal(timeTicks(t0, Date.UTC(2026, 5, 1))[0].label.length, '2026-03-01'.length);
});

test('layout: points above the threshold line are exactly the jumps; time runs left to right', () => {
  const residuals = [
    residual('2026-03-01T06:00:00.000000Z', 1.2),
    residual('2026-03-01T12:00:00.000000Z', 2.9),
    residual('2026-03-02T12:00:00.000000Z', 250.0, 4.5, 'jump-pending'),
    residual('2026-03-02T18:00:00.000000Z', 0.8, 4.5, 'maneuver-confirmed'),
    residual('2026-03-02T18:00:00.000000Z', 240.0, 4.5, 'not-continued'),
  ];
  const burns = [{ epoch: '2026-03-02T07:00:00.000000Z', dv_mps: 1.0004, report_id: 'r1', duration_s: 0 }];
  for (const log of [true, false]) {
    const layout = layoutResidualPlot(residuals, burns, { log });
    assert.equal(layout.points.length, residuals.length);
    assert.equal(layout.thresholdSegments.length, 1);
    const line = layout.thresholdSegments[0];
    assert.equal(line.x0, layout.area.left);
    assert.equal(line.x1, layout.area.right);
    for (const p of layout.points) {
      assert.equal(p.y < line.y, p.distance_sigma > p.threshold_sigma, `${p.epoch} ${p.distance_sigma}`);
      assert.ok(p.x > layout.area.left && p.x < layout.area.right);
      assert.ok(p.y >= layout.area.top && p.y <= layout.area.bottom);
    }
    for (let i = 1; i < layout.points.length; i += 1) {
      assert.ok(layout.points[i].x >= layout.points[i - 1].x);
    }
    // The burn between the OD at 03-01 12:00 and the one at 03-02 12:00, at 19/24 of that span.
    const [burn] = layout.burns;
    const [, before, after] = layout.points;
    assert.ok(Math.abs((burn.x - before.x) / (after.x - before.x) - 19 / 24) < 1e-9);
    assert.equal(burn.label, 'Δv 1.00 m/s');
  }
  // On the log axis equal ratios are equal distances: 1.2 -> 2.9 -> 250 in log10.
  const log = layoutResidualPlot(residuals, burns, { log: true }).points;
  const perDecade = (log[0].y - log[1].y) / Math.log10(2.9 / 1.2);
  assert.ok(Math.abs((log[1].y - log[2].y) / Math.log10(250 / 2.9) - perDecade) < 1e-9);
});

test('layout: a singular covariance (null or infinite distance) is drawn at the top edge', () => {
  const layout = layoutResidualPlot([residual('2026-03-01T06:00:00Z', null),
                                     residual('2026-03-01T12:00:00Z', Infinity),
                                     residual('2026-03-01T18:00:00Z', 2.0)], [], { log: true });
  assert.equal(layout.points[0].y, layout.area.top);
  assert.equal(layout.points[1].y, layout.area.top);
  assert.ok(layout.points[0].above && layout.points[1].above && !layout.points[2].above);
});

test('layout: a change of threshold (state test to TLE test) splits the line halfway', () => {
  const layout = layoutResidualPlot([
    residual('2026-03-01T00:00:00Z', 1, 4.5), residual('2026-03-01T06:00:00Z', 1, 4.5),
    residual('2026-03-01T12:00:00Z', 1, 3.3), residual('2026-03-01T18:00:00Z', 1, 3.3),
  ], [], { log: false });
  assert.deepEqual(layout.thresholdSegments.map((s) => s.value), [4.5, 3.3]);
  const [first, second] = layout.thresholdSegments;
  const [, p1, p2] = layout.points;
  assert.equal(first.x1, (p1.x + p2.x) / 2);
  assert.equal(second.x0, first.x1);
  assert.ok(second.y > first.y);
});

test('labels and classes', () => {
  assert.equal(formatSigma(4.4), '4.4');
  assert.equal(formatSigma(249.77), '250');
  assert.equal(formatSigma(0.0123), '0.012');
  assert.equal(formatSigma(123456), '1.2e+5');
  assert.equal(formatSigma(Infinity), '∞');
  assert.equal(norm3([3, 4, 12]), 13);
  assert.equal(verdictClass('jump-pending'), 'verdict-jump-pending');
  assert.equal(verdictClass('a b<c>'), 'verdict-a-b-c-');
});
