// End to end: the real argusd (temporary SQLite store, DDS on loopback), fed the bundled demo
// sample by the real `argus replay`, and its dashboard driven in Debian's headless Chromium
// through playwright-core. Checks what a person would see: the catalog, the recent reports, the
// residual plot of the maneuvered object (one point per tested OD pair, the threshold, the burn
// marker) and the report details; then that the page says so when argusd goes away.
//
// Environment (ctest sets it, tests/e2e/CMakeLists.txt): ARGUSD_BIN, ARGUS_BIN (required),
// CYCLONEDDS_URI (the loopback profile), ARGUS_E2E_DOMAIN (default 80), ARGUS_E2E_OUT_DIR (the
// screenshot's folder, default the temporary folder), CHROMIUM_BIN (default /usr/bin/chromium).
// Exit code 77 (ctest SKIP_RETURN_CODE) when node_modules is missing (run `npm ci` here).
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';

import { norm3, parseUtc } from '../../services/argusd/web/plot.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '..', '..');

if (!existsSync(path.join(here, 'node_modules', 'playwright-core'))) {
  console.log('SKIP: tests/e2e/node_modules is missing; run `npm ci` in tests/e2e ' +
              '(tests/run-all.sh does) to install playwright-core');
  process.exit(77);
}
const { chromium } = await import('playwright-core');

const argusdBin = process.env.ARGUSD_BIN;
const argusBin = process.env.ARGUS_BIN;
const domain = process.env.ARGUS_E2E_DOMAIN ?? '80';
const chromiumBin = process.env.CHROMIUM_BIN ?? '/usr/bin/chromium';
const outDir = process.env.ARGUS_E2E_OUT_DIR ?? tmpdir();
const samplePath = path.join(repo, 'tests', 'data', 'demo', 'sample-states.jsonl');
const truthPath = path.join(repo, 'tests', 'data', 'demo', 'sample-truth.jsonl');
const childEnv = {
  ...process.env,
  CYCLONEDDS_URI: process.env.CYCLONEDDS_URI ??
      `file://${path.join(repo, 'deploy', 'cyclonedds-loopback.xml')}`,
};

const sample = readFileSync(samplePath, 'utf8').trim().split('\n').map((line) => JSON.parse(line));
const truth = readFileSync(truthPath, 'utf8').trim().split('\n').map((line) => JSON.parse(line));
const sampleIds = [...new Set(sample.map((od) => od.object_id))].sort();
const odsPerObject = new Map(sampleIds.map((id) => [id, sample.filter((od) => od.object_id === id)]));
const burnTruth = truth.find((t) => t.kind === 'burn');

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// ---------------------------------------------------------------------------------------------
// argusd and argus as child processes

let workDir;
let argusd;
let argusdLog = '';
let argusdExit = null;
let baseUrl;
let context;
let page;
const consoleErrors = [];
const foreignRequests = [];

function startArgusd() {
  argusd = spawn(argusdBin, ['--domain', domain, '--store', `sqlite://${path.join(workDir, 'argus.db')}`,
                             '--http', '127.0.0.1:0'],
                 { env: childEnv, stdio: ['ignore', 'pipe', 'pipe'] });
  argusd.stdout.on('data', (chunk) => { argusdLog += chunk; });
  argusd.stderr.on('data', (chunk) => { argusdLog += chunk; });
  argusdExit = new Promise((resolve) => argusd.on('exit', (code, signal) => resolve({ code, signal })));
}

async function waitFor(what, predicate, timeoutMs) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const value = await predicate();
    if (value) {
      return value;
    }
    if (Date.now() > deadline) {
      throw new Error(`timed out after ${timeoutMs / 1000} s waiting for ${what}\nargusd log:\n${argusdLog}`);
    }
    await sleep(200);
  }
}

function run(command, args) {
  return new Promise((resolve, reject) => {
    const child = spawn(command, args, { env: childEnv, stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (chunk) => { output += chunk; });
    child.stderr.on('data', (chunk) => { output += chunk; });
    child.on('error', reject);
    child.on('exit', (code) => resolve({ code, output }));
  });
}

async function api(pathAndQuery) {
  const response = await fetch(`${baseUrl}${pathAndQuery}`);
  return { status: response.status, body: response.status === 200 ? await response.json() : null };
}

async function stopArgusd() {
  if (!argusd || argusd.exitCode !== null || argusd.signalCode !== null) {
    return argusdExit && (await argusdExit);
  }
  argusd.kill('SIGTERM');
  const result = await Promise.race([argusdExit, sleep(30_000).then(() => null)]);
  if (result === null) {
    argusd.kill('SIGKILL');
    return { code: null, signal: 'SIGKILL (no exit 30 s after SIGTERM)' };
  }
  return result;
}

process.on('exit', () => {
  if (argusd && argusd.exitCode === null && argusd.signalCode === null) {
    argusd.kill('SIGKILL');
  }
});

before(async () => {
  assert.ok(argusdBin && existsSync(argusdBin), `ARGUSD_BIN must name the argusd binary (got ${argusdBin})`);
  assert.ok(argusBin && existsSync(argusBin), `ARGUS_BIN must name the argus binary (got ${argusBin})`);
  assert.ok(existsSync(chromiumBin), `${chromiumBin} is missing: apt-get install chromium`);
  workDir = mkdtempSync(path.join(tmpdir(), 'argus-e2e-'));

  startArgusd();
  const port = await waitFor('argusd to log its HTTP port', () => {
    const match = /http: serving on 127\.0\.0\.1:(\d+)/.exec(argusdLog);
    return match ? Number(match[1]) : null;
  }, 30_000);
  baseUrl = `http://127.0.0.1:${port}`;
  await waitFor('argusd ready', () => argusdLog.includes('argusd ready'), 30_000);

  const replay = await run(argusBin, ['replay', samplePath, '--domain', domain]);
  assert.equal(replay.code, 0, `argus replay failed:\n${replay.output}`);

  // Every OD processed (each track's head is its last OD in the sample) and the demo's burn
  // reported.
  await waitFor('every demo OD to reach its track', async () => {
    for (const [id, ods] of odsPerObject) {
      const track = await api(`/v1/objects/${id}/track`);
      if (track.status !== 200 ||
          parseUtc(track.body.last_od.epoch) !== parseUtc(ods.at(-1).epoch)) {
        return false;
      }
    }
    return true;
  }, 60_000);
  await waitFor(`a report for ${burnTruth.object_id}`, async () => {
    const reports = await api(`/v1/reports?object=${burnTruth.object_id}`);
    return reports.status === 200 && reports.body.length > 0;
  }, 60_000);

  const profile = path.join(workDir, 'chromium-profile');
  mkdirSync(profile);
  context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumBin,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1360, height: 1000 },
  });
  page = context.pages()[0] ?? (await context.newPage());
  page.on('console', (message) => {
    if (message.type() === 'error') {
      consoleErrors.push(message.text());
    }
  });
  page.on('pageerror', (error) => consoleErrors.push(String(error)));
  page.on('request', (request) => {
    const url = request.url();
    if (!url.startsWith(`${baseUrl}/`) && !url.startsWith('data:')) {
      foreignRequests.push(url);
    }
  });
  await page.goto(`${baseUrl}/`);
});

after(async () => {
  if (context) {
    await context.close();
  }
  await stopArgusd();
  if (workDir) {
    rmSync(workDir, { recursive: true, force: true });
  }
});

// ---------------------------------------------------------------------------------------------

test('argusd serves the page and its files with their content types, nothing else under /static', async () => {
  const expected = {
    '/': 'text/html; charset=utf-8',
    '/static/app.js': 'text/javascript; charset=utf-8',
    '/static/plot.js': 'text/javascript; charset=utf-8',
    '/static/style.css': 'text/css; charset=utf-8',
  };
  for (const [url, type] of Object.entries(expected)) {
    const response = await fetch(`${baseUrl}${url}`);
    assert.equal(response.status, 200, url);
    assert.equal(response.headers.get('content-type'), type, url);
    assert.match(response.headers.get('content-security-policy'), /default-src 'none'/, url);
  }
  // The embedded bytes are the source files' bytes.
  const served = await (await fetch(`${baseUrl}/static/plot.js`)).text();
  assert.equal(served, readFileSync(path.join(repo, 'services', 'argusd', 'web', 'plot.js'), 'utf8'));
  for (const missing of ['/static/nope.js', '/static/..%2Fdashboard.cpp', '/index.html']) {
    assert.equal((await fetch(`${baseUrl}${missing}`)).status, 404, missing);
  }
});

test('the catalog lists every demo object with its accepted OD count', async () => {
  const catalog = page.getByRole('table', { name: 'Catalog' });
  await page.waitForFunction((n) => document.querySelectorAll('#catalog-body tr').length === n,
                             sampleIds.length, { timeout: 15_000 });
  const rows = await catalog.locator('tbody tr').all();
  const shown = [];
  for (const row of rows) {
    const cells = await row.locator('th, td').allInnerTexts();
    shown.push(cells);
  }
  assert.deepEqual(shown.map((cells) => cells[0]), sampleIds);
  for (const cells of shown) {
    const track = await api(`/v1/objects/${cells[0]}/track`);
    assert.equal(Number(cells[1]), track.body.accepted_count, `ODs accepted of ${cells[0]}`);
    const reports = await api(`/v1/reports?object=${cells[0]}`);
    assert.equal(Number(cells[3]), reports.body.length, `reports of ${cells[0]}`);
    if (reports.body.length === 0) {
      // An object that never maneuvered had every one of its ODs accepted.
      assert.equal(Number(cells[1]), odsPerObject.get(cells[0]).length, `ODs accepted of ${cells[0]}`);
    }
  }
  const status = await page.getByRole('status').innerText();
  assert.match(status, /Connected to argusd/);
});

test('the recent-report table shows the maneuvered object with its dv', async () => {
  const table = page.getByRole('table', { name: 'Recent maneuver reports' });
  const row = table.locator('tbody tr', { has: page.getByRole('link', { name: burnTruth.object_id, exact: true }) });
  await row.waitFor({ timeout: 15_000 });
  const [report] = (await api(`/v1/reports?object=${burnTruth.object_id}`)).body;
  const cells = await row.first().locator('th, td').allInnerTexts();
  assert.equal(cells[0], burnTruth.object_id);
  assert.equal(cells[2], report.model);
  assert.equal(cells[3], report.dv_total_mps.toFixed(3));
  assert.equal(cells[4], report.confirmed === false ? 'no' : 'yes');
  // What is shown is the demo's burn: 1 m/s (sample-truth.jsonl) within 20 %.
  assert.ok(Math.abs(Number(cells[3]) - burnTruth.dv_mps) < 0.2 * burnTruth.dv_mps, cells[3]);
  // The burn time shown lies between the ODs that bracket the true burn.
  const shownBurn = parseUtc(cells[1].replace(' ', 'T'));
  assert.ok(Math.abs(shownBurn - parseUtc(burnTruth.epoch)) < 6 * 3600e3, cells[1]);
});

test('clicking the object draws one point per tested OD pair, the threshold and the burn marker', async () => {
  const id = burnTruth.object_id;
  await page.getByRole('table', { name: 'Recent maneuver reports' })
      .getByRole('link', { name: id, exact: true }).first().click();
  await page.getByRole('heading', { name: `Object ${id}` }).waitFor();
  const residuals = await api(`/v1/objects/${id}/residuals?limit=5000`);
  assert.equal(residuals.status, 200, 'GET /v1/objects/{id}/residuals');
  const expectedPoints = residuals.body.residuals.length;
  assert.ok(expectedPoints >= odsPerObject.get(id).length - 1, `${expectedPoints} residuals`);
  const plot = page.getByRole('img', { name: `Residual distance of object ${id}` });
  await plot.waitFor({ timeout: 15_000 });
  await page.waitForFunction((n) => document.querySelectorAll('svg.residual-plot circle.point').length === n,
                             expectedPoints, { timeout: 15_000 });

  const drawn = await page.evaluate(() => ({
    points: [...document.querySelectorAll('svg.residual-plot circle.point')].map((c) => ({
      epoch: c.dataset.epoch, x: Number(c.getAttribute('cx')), y: Number(c.getAttribute('cy')),
      distance: Number(c.dataset.distanceSigma), verdict: c.dataset.verdict,
    })),
    thresholds: [...document.querySelectorAll('svg.residual-plot line.threshold')].map((l) => ({
      value: Number(l.dataset.thresholdSigma), y: Number(l.getAttribute('y1')),
      x0: Number(l.getAttribute('x1')), x1: Number(l.getAttribute('x2')),
    })),
    burns: [...document.querySelectorAll('svg.residual-plot g.burn-marker')].map((g) => ({
      epoch: g.dataset.epoch, x: Number(g.querySelector('line').getAttribute('x1')),
      label: g.querySelector('text').textContent,
    })),
    description: document.querySelector('svg.residual-plot desc').textContent,
  }));
  assert.match(drawn.description, new RegExp(`^${expectedPoints} tested OD pairs`));

  // The threshold line is the API's threshold, and a point sits above it exactly when its
  // distance exceeds the threshold: the plot tells jumps from consistent ODs as the test did.
  assert.ok(drawn.thresholds.length >= 1, 'a threshold line');
  const apiThresholds = new Set(residuals.body.residuals.map((r) => r.threshold_sigma));
  for (const line of drawn.thresholds) {
    assert.ok(apiThresholds.has(line.value), `threshold ${line.value}`);
  }
  const thresholdAt = (x) => drawn.thresholds.find((l) => x >= l.x0 - 1e-6 && x <= l.x1 + 1e-6);
  let above = 0;
  for (const p of drawn.points) {
    const line = thresholdAt(p.x);
    assert.ok(line, `a threshold under the point at ${p.epoch}`);
    if (p.distance > line.value) {
      above += 1;
      assert.ok(p.y < line.y, `${p.epoch}: ${p.distance} σ above ${line.value} σ`);
    } else {
      assert.ok(p.y > line.y, `${p.epoch}: ${p.distance} σ below ${line.value} σ`);
    }
  }
  assert.ok(above >= 1, 'the jump is above the threshold');
  const expectedAbove = residuals.body.residuals.filter((r) => r.distance_sigma > r.threshold_sigma).length;
  assert.equal(above, expectedAbove);

  // One marker per reported burn, between the points of the ODs bracketing it, labelled with its
  // delta-v.
  const reports = (await api(`/v1/reports?object=${id}`)).body;
  const burns = reports.flatMap((r) => r.burns);
  assert.equal(drawn.burns.length, burns.length);
  for (const burn of burns) {
    const marker = drawn.burns.find((m) => m.epoch === burn.start);
    assert.ok(marker, `a marker at ${burn.start}`);
    assert.equal(marker.label, `Δv ${norm3(burn.dv_rtn_mps).toFixed(2)} m/s`);
    const t = parseUtc(burn.start);
    const before = drawn.points.filter((p) => parseUtc(p.epoch) < t).map((p) => p.x);
    const later = drawn.points.filter((p) => parseUtc(p.epoch) > t).map((p) => p.x);
    assert.ok(before.length && later.length, 'ODs on both sides of the burn');
    assert.ok(marker.x > Math.max(...before) && marker.x < Math.min(...later),
              `marker x ${marker.x} between its ODs`);
  }
});

test('the report details show the model, the burns and the post-burn state', async () => {
  const id = burnTruth.object_id;
  const [report] = (await api(`/v1/reports?object=${id}`)).body;
  const article = page.getByRole('article', { name: `Report ${report.report_id}` });
  await article.waitFor();
  const facts = await article.locator('dl.facts').first().innerText();
  assert.match(facts, new RegExp(`Model\\s+${report.model}`));
  assert.match(facts, new RegExp(`Δv total\\s+${report.dv_total_mps.toFixed(3)} m/s`));
  const burnRows = article.getByRole('table', { name: `Burns of report ${report.report_id}` }).locator('tbody tr');
  assert.equal(await burnRows.count(), report.burns.length);
  const cells = await burnRows.first().locator('th, td').allInnerTexts();
  assert.equal(cells[3], report.burns[0].dv_rtn_mps.map((v) => v.toFixed(4)).join(', '));
  const text = await article.innerText();
  assert.match(text, /Post-burn state/);
  assert.match(text, new RegExp(`Position \\(km\\)\\s+${report.post_state.position_km[0].toFixed(3)}`));
  if (report.alternatives.length) {
    const alternatives = article.getByRole('table', { name: `Alternative models of report ${report.report_id}` });
    assert.equal(await alternatives.locator('tbody tr').count(), report.alternatives.length);
  }
  await page.screenshot({ path: path.join(outDir, 'dashboard.png'), fullPage: true });
});

test('the y axis switches to linear and keeps every point', async () => {
  const before = await page.locator('svg.residual-plot circle.point').count();
  await page.getByLabel('linear', { exact: true }).check();
  await page.waitForSelector('svg.residual-plot[data-scale="linear"]');
  assert.equal(await page.locator('svg.residual-plot circle.point').count(), before);
  const zero = await page.locator('svg.residual-plot .tick-label.y').first().textContent();
  assert.equal(Number(zero), 0);
  await page.getByLabel('log', { exact: true }).check();
  await page.waitForSelector('svg.residual-plot[data-scale="log"]');
});

test('an object without reports says so', async () => {
  const reported = new Set((await api('/v1/reports')).body.map((r) => r.object_id));
  const quiet = sampleIds.find((id) => !reported.has(id));
  assert.ok(quiet, 'a demo object without reports');
  await page.getByRole('table', { name: 'Catalog' }).getByRole('link', { name: quiet, exact: true }).click();
  await page.getByRole('heading', { name: `Object ${quiet}` }).waitFor();
  await page.getByText(`No maneuver reports for ${quiet}.`).waitFor({ timeout: 15_000 });
  await page.waitForFunction(() => document.querySelectorAll('svg.residual-plot g.burn-marker').length === 0 &&
                                   document.querySelectorAll('svg.residual-plot circle.point').length > 0,
                             undefined, { timeout: 15_000 });
});

test('the page loads nothing from outside argusd and logs no errors', () => {
  assert.deepEqual(foreignRequests, []);
  assert.deepEqual(consoleErrors, []);
});

test('with argusd stopped the page says the API is unreachable', async () => {
  const result = await stopArgusd();
  assert.equal(result.code, 0, `argusd exit ${JSON.stringify(result)}\n${argusdLog}`);
  const status = page.getByRole('status');
  await page.waitForFunction(() => /API unreachable/.test(document.getElementById('status').textContent),
                             undefined, { timeout: 20_000 });
  assert.match(await status.innerText(), /API unreachable.*retrying/);
});
