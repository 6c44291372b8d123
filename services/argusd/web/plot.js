// The residual plot of one object, drawn as SVG by hand (no library, nothing fetched at run time).
// x: the new OD's epoch (UTC); y: the jump test's distance in sigmas (sqrt of the chi-square,
// libs/maneuver's JumpTestResult) on a log or linear axis; the test's threshold as a line; one
// point per tested OD pair, coloured by the pipeline's verdict (style.css); a vertical marker at
// each reported burn, labelled with its delta-v.
//
// layoutResidualPlot() is pure (numbers in, coordinates out) so that tests/e2e/plot.test.mjs can
// check it in Node; renderResidualPlot() turns a layout into SVG elements in the browser.

const SVG_NS = 'http://www.w3.org/2000/svg';
const MS_PER_MINUTE = 60_000;
const MS_PER_HOUR = 60 * MS_PER_MINUTE;
const MS_PER_DAY = 24 * MS_PER_HOUR;

// "2026-03-01T12:00:00.123456Z" -> milliseconds since 1970 (UTC), fraction kept below 1 ms.
// Date.parse accepts only what ECMA-262's date-time format allows (3 fraction digits), so the
// string is split here. A leap second (":60") lands on the next minute's first second: a plot
// cannot show the difference.
export function parseUtc(iso) {
  const match = /^(\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2}):(\d{2})(\.\d+)?Z$/.exec(iso ?? '');
  if (!match) {
    return Number.NaN;
  }
  const [, year, month, day, hour, minute, second, fraction] = match;
  const whole = Date.UTC(+year, +month - 1, +day, +hour, +minute, +second);
  return whole + (fraction ? Number(fraction) * 1000 : 0);
}

// Euclidean norm of a 3-vector (a burn's dv_rtn_mps).
export function norm3(v) {
  return Math.hypot(v[0], v[1], v[2]);
}

// A number in sigmas as a person reads it on a plot.
export function formatSigma(value) {
  if (!Number.isFinite(value)) {
    return value > 0 ? '∞' : String(value);
  }
  const magnitude = Math.abs(value);
  if (magnitude === 0) {
    return '0';
  }
  if (magnitude >= 10_000) {
    return value.toExponential(1);
  }
  if (magnitude >= 100) {
    return value.toFixed(0);
  }
  if (magnitude >= 1) {
    return value.toFixed(1);
  }
  return value.toPrecision(2);
}

function decadeLabel(exponent) {
  if (exponent >= -3 && exponent <= 4) {
    return String(10 ** exponent).replace(/(\.\d*?)0+$/, '$1');
  }
  return `1e${exponent}`;
}

// A "nice" step (1, 2 or 5 times a power of ten) that splits `span` into about `count` parts.
export function niceStep(span, count) {
  const raw = span / Math.max(count, 1);
  const power = 10 ** Math.floor(Math.log10(raw));
  for (const factor of [1, 2, 5, 10]) {
    if (factor * power >= raw) {
      return factor * power;
    }
  }
  return 10 * power;
}

// Time tick steps from one minute to a year; the first giving at most `maxTicks` ticks is used.
const TIME_STEPS_MS = [
  MS_PER_MINUTE, 5 * MS_PER_MINUTE, 15 * MS_PER_MINUTE, 30 * MS_PER_MINUTE, MS_PER_HOUR,
  2 * MS_PER_HOUR, 3 * MS_PER_HOUR, 6 * MS_PER_HOUR, 12 * MS_PER_HOUR, MS_PER_DAY, 2 * MS_PER_DAY,
  7 * MS_PER_DAY, 14 * MS_PER_DAY, 30 * MS_PER_DAY, 91 * MS_PER_DAY, 365 * MS_PER_DAY,
];

function pad2(n) {
  return String(n).padStart(2, '0');
}

export function formatTimeTick(ms, stepMs) {
  const d = new Date(ms);
  const date = `${d.getUTCFullYear()}-${pad2(d.getUTCMonth() + 1)}-${pad2(d.getUTCDate())}`;
  if (stepMs >= MS_PER_DAY) {
    return date;
  }
  return `${date.slice(5)} ${pad2(d.getUTCHours())}:${pad2(d.getUTCMinutes())}`;
}

// Ticks at UTC multiples of the chosen step inside [t0, t1].
export function timeTicks(t0, t1, maxTicks = 7) {
  const span = Math.max(t1 - t0, 1);
  let step = TIME_STEPS_MS.find((s) => span / s <= maxTicks);
  if (step === undefined) {
    step = MS_PER_DAY * 365 * Math.ceil(span / (MS_PER_DAY * 365 * maxTicks));
  }
  const ticks = [];
  for (let t = Math.ceil(t0 / step) * step; t <= t1; t += step) {
    ticks.push({ value: t, label: formatTimeTick(t, step) });
  }
  return ticks;
}

// The y domain and ticks. Log: whole decades around every positive finite distance and the
// thresholds; linear: from 0 to a nice bound above the largest.
export function yAxis(values, log) {
  const finite = values.filter((v) => Number.isFinite(v));
  if (log) {
    const positive = finite.filter((v) => v > 0);
    let lo = positive.length ? Math.floor(Math.log10(Math.min(...positive))) : 0;
    let hi = positive.length ? Math.ceil(Math.log10(Math.max(...positive))) : 1;
    if (hi <= lo) {
      hi = lo + 1;
    }
    const every = Math.max(1, Math.ceil((hi - lo) / 8));
    lo = Math.floor(lo / every) * every;
    hi = Math.ceil(hi / every) * every;
    const ticks = [];
    for (let e = lo; e <= hi; e += every) {
      ticks.push({ value: 10 ** e, label: decadeLabel(e) });
    }
    return { min: 10 ** lo, max: 10 ** hi, ticks };
  }
  const largest = finite.length ? Math.max(...finite, 0) : 1;
  const step = niceStep(largest > 0 ? largest * 1.05 : 1, 5);
  const max = Math.max(step, Math.ceil((largest * 1.05) / step) * step);
  // As many decimals as the step needs (0.2 -> "0.4", 50 -> "100"); i * step, not a running
  // sum, so that no rounding error piles up.
  const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  const ticks = [];
  for (let i = 0; i * step <= max + step / 2; i += 1) {
    ticks.push({ value: i * step, label: (i * step).toFixed(decimals) });
  }
  return { min: 0, max, ticks };
}

// Plot geometry. `residuals`: the /v1/objects/{id}/residuals entries; `burns`: [{epoch (UTC ISO),
// dv_mps, report_id, duration_s}]; options: {log, width, height}. Returns coordinates only.
export function layoutResidualPlot(residuals, burns, options = {}) {
  const log = options.log ?? true;
  const width = options.width ?? 820;
  const height = options.height ?? 340;
  const area = { left: 64, right: width - 24, top: 34, bottom: height - 46 };

  const points = residuals
    // A singular residual covariance gives +infinity, which JSON carries as null.
    .map((r) => ({
      ...r,
      time: parseUtc(r.epoch),
      distance_sigma: typeof r.distance_sigma === 'number' ? r.distance_sigma : Infinity,
    }))
    .filter((p) => Number.isFinite(p.time))
    .sort((a, b) => a.time - b.time);
  const burnTimes = burns
    .map((b) => ({ ...b, time: parseUtc(b.epoch) }))
    .filter((b) => Number.isFinite(b.time));

  const times = [...points.map((p) => p.time), ...burnTimes.map((b) => b.time),
                 ...burnTimes.map((b) => b.time + 1000 * (b.duration_s ?? 0))];
  let t0 = times.length ? Math.min(...times) : 0;
  let t1 = times.length ? Math.max(...times) : MS_PER_DAY;
  if (t1 - t0 < MS_PER_MINUTE) {
    t0 -= 30 * MS_PER_MINUTE;
    t1 += 30 * MS_PER_MINUTE;
  }
  const margin = 0.03 * (t1 - t0);
  t0 -= margin;
  t1 += margin;
  const x = (t) => area.left + ((t - t0) / (t1 - t0)) * (area.right - area.left);

  const thresholds = points.map((p) => p.threshold_sigma).filter((v) => v > 0);
  const axis = yAxis([...points.map((p) => p.distance_sigma), ...thresholds], log);
  const yOf = (v) => {
    if (!Number.isFinite(v)) {
      return area.top;  // a singular covariance: infinitely far, drawn at the top edge
    }
    const clamped = Math.min(Math.max(v, axis.min), axis.max);
    const f = log ? (Math.log10(clamped) - Math.log10(axis.min)) /
                        (Math.log10(axis.max) - Math.log10(axis.min))
                  : (clamped - axis.min) / (axis.max - axis.min);
    return area.bottom - f * (area.bottom - area.top);
  };

  const laidPoints = points.map((p) => ({
    x: x(p.time),
    y: yOf(p.distance_sigma),
    epoch: p.epoch,
    previous_epoch: p.previous_epoch,
    comparison: p.comparison,
    verdict: p.verdict,
    distance_sigma: p.distance_sigma,
    threshold_sigma: p.threshold_sigma,
    above: p.threshold_sigma > 0 && p.distance_sigma > p.threshold_sigma,
  }));

  // The threshold as horizontal segments, one per run of points sharing a threshold (a track
  // that switched test, e.g. state to TLE, changes threshold); the switch halfway between two
  // points; the first and last run reach the plot's edges.
  const thresholdSegments = [];
  const withThreshold = laidPoints.filter((p) => p.threshold_sigma > 0);
  for (let i = 0; i < withThreshold.length;) {
    let j = i;
    while (j + 1 < withThreshold.length &&
           withThreshold[j + 1].threshold_sigma === withThreshold[i].threshold_sigma) {
      j += 1;
    }
    const x0 = i === 0 ? area.left : (withThreshold[i - 1].x + withThreshold[i].x) / 2;
    const x1 = j === withThreshold.length - 1 ? area.right
                                              : (withThreshold[j].x + withThreshold[j + 1].x) / 2;
    const value = withThreshold[i].threshold_sigma;
    thresholdSegments.push({ x0, x1, y: yOf(value), value });
    i = j + 1;
  }

  // Burn markers; labels that would overlap the previous one drop a row.
  const laidBurns = burnTimes.sort((a, b) => a.time - b.time).map((b) => ({
    x: x(b.time),
    x_end: x(b.time + 1000 * (b.duration_s ?? 0)),
    epoch: b.epoch,
    dv_mps: b.dv_mps,
    report_id: b.report_id,
    label: `Δv ${b.dv_mps.toFixed(2)} m/s`,
    row: 0,
  }));
  for (let i = 1; i < laidBurns.length; i += 1) {
    if (laidBurns[i].x - laidBurns[i - 1].x < 90) {
      laidBurns[i].row = (laidBurns[i - 1].row + 1) % 2;
    }
  }

  const xTicks = timeTicks(t0, t1).map((t) => ({ x: x(t.value), label: t.label }));
  const yTicks = axis.ticks.map((t) => ({ y: yOf(t.value), label: t.label }));
  return {
    width, height, area, log, points: laidPoints, thresholdSegments, burns: laidBurns, xTicks,
    yTicks, yMin: axis.min, yMax: axis.max,
  };
}

function svg(tag, attributes = {}, text = undefined) {
  const element = document.createElementNS(SVG_NS, tag);
  for (const [name, value] of Object.entries(attributes)) {
    element.setAttribute(name, String(value));
  }
  if (text !== undefined) {
    element.textContent = text;
  }
  return element;
}

// Verdicts are the pipeline's words ("jump-pending"); as a CSS class only [a-z0-9-] is kept.
export function verdictClass(verdict) {
  return `verdict-${String(verdict ?? 'unknown').toLowerCase().replace(/[^a-z0-9-]/g, '-')}`;
}

// Draws the plot into `container` (replacing what was there). Returns the layout it drew.
export function renderResidualPlot(container, objectId, residuals, burns, options = {}) {
  const layout = layoutResidualPlot(residuals, burns, options);
  const { area } = layout;
  const root = svg('svg', {
    viewBox: `0 0 ${layout.width} ${layout.height}`,
    class: 'residual-plot',
    role: 'img',
    'aria-labelledby': 'residual-plot-title residual-plot-desc',
    'data-scale': layout.log ? 'log' : 'linear',
  });
  const aboveCount = layout.points.filter((p) => p.above).length;
  const threshold = layout.thresholdSegments.map((s) => `${formatSigma(s.value)} σ`).join(', ');
  root.append(
      svg('title', { id: 'residual-plot-title' }, `Residual distance of object ${objectId}`),
      svg('desc', { id: 'residual-plot-desc' },
          `${layout.points.length} tested OD pairs, ${aboveCount} above the threshold` +
              (threshold ? ` (${threshold})` : '') + `, ${layout.burns.length} burns marked.`));

  // Grid and axes.
  const grid = svg('g', { class: 'grid' });
  for (const tick of layout.yTicks) {
    grid.append(svg('line', { x1: area.left, x2: area.right, y1: tick.y, y2: tick.y }));
  }
  for (const tick of layout.xTicks) {
    grid.append(svg('line', { x1: tick.x, x2: tick.x, y1: area.top, y2: area.bottom }));
  }
  root.append(grid);
  const axes = svg('g', { class: 'axes' });
  axes.append(svg('rect', {
    x: area.left, y: area.top, width: area.right - area.left, height: area.bottom - area.top,
    class: 'frame',
  }));
  for (const tick of layout.yTicks) {
    axes.append(svg('text', { x: area.left - 6, y: tick.y + 4, class: 'tick-label y' }, tick.label));
  }
  for (const tick of layout.xTicks) {
    axes.append(svg('text', { x: tick.x, y: area.bottom + 16, class: 'tick-label x' }, tick.label));
  }
  axes.append(svg('text', { x: (area.left + area.right) / 2, y: layout.height - 8,
                            class: 'axis-title' },
                  'OD epoch (UTC)'));
  axes.append(svg('text', {
    x: 14, y: (area.top + area.bottom) / 2, class: 'axis-title',
    transform: `rotate(-90 14 ${(area.top + area.bottom) / 2})`,
  }, `distance (σ, ${layout.log ? 'log' : 'linear'})`));
  root.append(axes);

  // Burn markers under the points.
  const markers = svg('g', { class: 'burns' });
  for (const burn of layout.burns) {
    const marker = svg('g', {
      class: 'burn-marker', 'data-epoch': burn.epoch, 'data-dv-mps': burn.dv_mps,
      'data-report-id': burn.report_id,
    });
    marker.append(svg('title', {}, `Burn at ${burn.epoch}: ${burn.label}`));
    if (burn.x_end - burn.x >= 1) {
      marker.append(svg('rect', {
        x: burn.x, y: area.top, width: burn.x_end - burn.x, height: area.bottom - area.top,
        class: 'burn-span',
      }));
    }
    marker.append(svg('line', { x1: burn.x, x2: burn.x, y1: area.top, y2: area.bottom }));
    const nearRightEdge = burn.x > area.right - 100;
    marker.append(svg('text', {
      x: nearRightEdge ? burn.x - 4 : burn.x + 4, y: area.top - 20 + 12 * burn.row,
      class: 'burn-label', 'text-anchor': nearRightEdge ? 'end' : 'start',
    }, burn.label));
    markers.append(marker);
  }
  root.append(markers);

  const thresholdGroup = svg('g', { class: 'thresholds' });
  for (const segment of layout.thresholdSegments) {
    thresholdGroup.append(svg('line', {
      x1: segment.x0, x2: segment.x1, y1: segment.y, y2: segment.y, class: 'threshold',
      'data-threshold-sigma': segment.value,
    }));
  }
  const lastSegment = layout.thresholdSegments.at(-1);
  if (lastSegment) {
    thresholdGroup.append(svg('text', { x: area.right - 4, y: lastSegment.y - 5,
                                        class: 'threshold-label' },
                              `threshold ${formatSigma(lastSegment.value)} σ`));
  }
  root.append(thresholdGroup);

  const pointGroup = svg('g', { class: 'points' });
  for (const p of layout.points) {
    const circle = svg('circle', {
      cx: p.x, cy: p.y, r: 4.5, class: `point ${verdictClass(p.verdict)}`, 'data-epoch': p.epoch,
      'data-distance-sigma': p.distance_sigma, 'data-verdict': p.verdict,
    });
    circle.append(svg('title', {},
                      `${p.epoch} against ${p.previous_epoch} (${p.comparison}): ` +
                          `${formatSigma(p.distance_sigma)} σ, ${p.verdict}`));
    pointGroup.append(circle);
  }
  root.append(pointGroup);

  container.replaceChildren(root);
  return layout;
}
