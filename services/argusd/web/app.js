// argusd's dashboard: the catalog, the recent maneuver reports and, for the object chosen, its
// residual plot and report details. Reads argusd's JSON API (same origin) every few seconds;
// builds the DOM with textContent only (object ids and report fields are data, never markup).
import { norm3, renderResidualPlot } from './plot.js';

const POLL_INTERVAL_MS = 5000;
const REQUEST_TIMEOUT_MS = 4000;
const CATALOG_LIMIT = 1000;
const RECENT_REPORT_COUNT = 50;
const RESIDUAL_LIMIT = 5000;

const view = {
  objectId: null,     // the object shown below the tables (from the URL's #object=...)
  reportId: null,     // the report to bring into view (#...&report=...)
  log: true,          // residual plot's y axis
  rendered: new Map(),  // section -> the JSON it was last drawn from, to redraw only on change
  catalog: new Map(),  // object_id -> its /v1/objects entry
};

// ---------------------------------------------------------------------------------------------
// Small DOM helpers

function el(tag, attributes = {}, ...children) {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === undefined || value === null || value === false) {
      continue;
    }
    if (name === 'text') {
      element.textContent = String(value);
    } else {
      element.setAttribute(name, value === true ? '' : String(value));
    }
  }
  for (const child of children) {
    if (child !== null && child !== undefined) {
      element.append(child instanceof Node ? child : document.createTextNode(String(child)));
    }
  }
  return element;
}

const $ = (id) => document.getElementById(id);

function showMessage(id, text, kind = 'info') {
  const box = $(id);
  box.textContent = text ?? '';
  box.hidden = !text;
  box.className = `message ${kind}`;
}

// "2026-03-02T07:00:00.000000Z" -> "2026-03-02 07:00:00Z" (trailing zero fraction dropped).
function shortUtc(iso) {
  if (!iso) {
    return '–';
  }
  return iso.replace('T', ' ').replace(/\.0+Z$/, 'Z').replace(/(\.\d*?)0+Z$/, '$1Z');
}

// A chi-square as a person compares them: one decimal, or 4 significant digits when large.
function chi2Text(value) {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    return '–';
  }
  return value < 1e6 ? value.toFixed(1) : value.toExponential(3);
}

function fixed(value, digits) {
  return typeof value === 'number' && Number.isFinite(value) ? value.toFixed(digits) : '–';
}

function objectLink(objectId, reportId = null) {
  const hash = new URLSearchParams({ object: objectId });
  if (reportId) {
    hash.set('report', reportId);
  }
  return el('a', { href: `#${hash}`, class: 'object-link' }, objectId);
}

// Redraws a section only when its data changed, so that polling does not disturb a reader.
function changed(section, data) {
  const json = JSON.stringify(data);
  if (view.rendered.get(section) === json) {
    return false;
  }
  view.rendered.set(section, json);
  return true;
}

// ---------------------------------------------------------------------------------------------
// API

class ApiUnreachable extends Error {}

// GET a JSON path. Resolves to {ok, status, body}; rejects with ApiUnreachable when no HTTP
// answer came (argusd down, network, timeout).
async function getJson(path) {
  const controller = new AbortController();
  const timer = setTimeout(() => controller.abort(), REQUEST_TIMEOUT_MS);
  try {
    let response;
    try {
      response = await fetch(path, { signal: controller.signal, headers: { Accept: 'application/json' } });
    } catch (error) {
      throw new ApiUnreachable(error.name === 'AbortError' ? 'no answer within 4 s' : error.message);
    }
    const text = await response.text();
    let body = null;
    try {
      body = JSON.parse(text);
    } catch {
      body = null;
    }
    return { ok: response.ok, status: response.status, body };
  } finally {
    clearTimeout(timer);
  }
}

function apiError(path, answer) {
  const detail = answer.body && answer.body.error ? `: ${answer.body.error}` : '';
  return `${path} answered HTTP ${answer.status}${detail}`;
}

// ---------------------------------------------------------------------------------------------
// Catalog

function renderCatalog(objects, total) {
  const rows = objects.map((o) => el('tr', {
    'data-object-id': o.object_id, class: o.object_id === view.objectId ? 'chosen' : undefined,
  },
      el('th', { scope: 'row' }, objectLink(o.object_id)),
      el('td', { class: 'number' }, o.accepted_count),
      el('td', {}, shortUtc(o.last_epoch)),
      el('td', { class: 'number' }, o.report_count ?? 0),
      el('td', {}, o.pending ? 'jump pending' : 'no')));
  $('catalog-body').replaceChildren(...rows);
  $('catalog-count').textContent = objects.length >= total
      ? `${objects.length} object${objects.length === 1 ? '' : 's'}`
      : `first ${objects.length} objects (use Find object for others)`;
  if (objects.length === 0) {
    showMessage('catalog-message', 'No objects yet: argusd has accepted no orbit determination.');
  } else {
    showMessage('catalog-message', '');
  }
}

// ---------------------------------------------------------------------------------------------
// Recent reports

function reportTime(report) {
  return report.burns && report.burns.length ? report.burns[0].start : report.detected_between[1];
}

function renderRecentReports(reports) {
  const newestFirst = [...reports]
      .sort((a, b) => (a.detected_between[1] < b.detected_between[1] ? 1 : -1))
      .slice(0, RECENT_REPORT_COUNT);
  const rows = newestFirst.map((r) => el('tr', { 'data-report-id': r.report_id },
      el('th', { scope: 'row' }, objectLink(r.object_id, r.report_id)),
      el('td', {}, shortUtc(reportTime(r))),
      el('td', {}, r.model),
      el('td', { class: 'number' }, fixed(r.dv_total_mps, 3)),
      el('td', {}, r.confirmed === false ? 'no' : 'yes')));
  $('reports-body').replaceChildren(...rows);
  $('reports-table').hidden = newestFirst.length === 0;
  showMessage('reports-message', newestFirst.length ? '' : 'No maneuver reports yet.');
}

// The newest reports: /v1/reports is ordered oldest first, so ask from the detection time of
// the RECENT_REPORT_COUNT-th newest object report the catalog knows (every object's
// last_report_epoch), which bounds the answer without fetching the whole history.
async function fetchRecentReports(objects) {
  const lastEpochs = objects.map((o) => o.last_report_epoch).filter(Boolean).sort().reverse();
  let path = '/v1/reports';
  if (lastEpochs.length > RECENT_REPORT_COUNT) {
    path += `?since=${encodeURIComponent(lastEpochs[RECENT_REPORT_COUNT - 1])}`;
  }
  const answer = await getJson(path);
  if (!answer.ok || !Array.isArray(answer.body)) {
    return { error: apiError(path, answer) };
  }
  return { reports: answer.body };
}

// ---------------------------------------------------------------------------------------------
// One object: residual plot and report details

function burnsOf(reports) {
  return reports.flatMap((r) => (r.burns ?? []).map((b) => ({
    epoch: b.start,
    duration_s: b.duration_s,
    dv_mps: norm3(b.dv_rtn_mps),
    report_id: r.report_id,
  })));
}

function definitionList(pairs) {
  const list = el('dl', { class: 'facts' });
  for (const [term, value] of pairs) {
    list.append(el('dt', {}, term), el('dd', {}, value));
  }
  return list;
}

function vectorText(v, digits) {
  return Array.isArray(v) ? v.map((x) => fixed(x, digits)).join(', ') : '–';
}

function sigmaOfDiagonal(covariance, index, scale) {
  // Lower triangle row by row (DESIGN.md): diagonal element k sits at k(k+3)/2.
  const value = covariance[(index * (index + 3)) / 2];
  return typeof value === 'number' && value >= 0 ? Math.sqrt(value) * scale : NaN;
}

function renderReport(report) {
  const headingId = `report-${report.report_id}-heading`;
  const article = el('article', {
    class: 'report', id: `report-${report.report_id}`, 'aria-labelledby': headingId,
    'data-report-id': report.report_id,
  });
  article.append(el('h4', { id: headingId }, `Report ${report.report_id}`));
  const fit = report.fit ?? {};
  article.append(definitionList([
    ['Model', report.model],
    ['Detected between', `${shortUtc(report.detected_between[0])} and ${shortUtc(report.detected_between[1])}`],
    ['Δv total', `${fixed(report.dv_total_mps, 3)} m/s`],
    ['Confirmed', report.confirmed === false ? 'no (not confirmed by a later OD)' : 'yes'],
    ['Fit', `χ² before ${chi2Text(fit.chi2_before)}, after ${chi2Text(fit.chi2_after)}, ` +
                `${fit.iterations ?? '–'} iterations${fit.method ? `, ${fit.method}` : ''}`],
  ]));

  const burnRows = (report.burns ?? []).map((b, i) => {
    const sigma = b.sigma ?? {};
    return el('tr', {},
        el('th', { scope: 'row' }, String(i + 1)),
        el('td', {}, shortUtc(b.start)),
        el('td', { class: 'number' }, fixed(b.duration_s, 1)),
        el('td', { class: 'number' }, vectorText(b.dv_rtn_mps, 4)),
        el('td', { class: 'number' }, fixed(norm3(b.dv_rtn_mps), 4)),
        el('td', { class: 'number' }, sigma.dv_rtn_mps ? vectorText(sigma.dv_rtn_mps, 4) : '–'),
        el('td', { class: 'number' }, fixed(sigma.start_s, 1)),
        el('td', { class: 'number' }, b.accel_mps2 == null ? '–' : b.accel_mps2.toExponential(3)));
  });
  article.append(el('table', { class: 'burns', 'aria-label': `Burns of report ${report.report_id}` },
      el('thead', {}, el('tr', {},
          el('th', { scope: 'col' }, 'Burn'), el('th', { scope: 'col' }, 'Start (UTC)'),
          el('th', { scope: 'col' }, 'Duration (s)'),
          el('th', { scope: 'col' }, 'Δv R, T, N (m/s)'), el('th', { scope: 'col' }, '|Δv| (m/s)'),
          el('th', { scope: 'col' }, '1σ Δv R, T, N (m/s)'), el('th', { scope: 'col' }, '1σ start (s)'),
          el('th', { scope: 'col' }, 'Accel (m/s²)'))),
      el('tbody', {}, ...burnRows)));

  const alternatives = report.alternatives ?? [];
  if (alternatives.length) {
    article.append(el('h5', {}, 'Alternative models'));
    article.append(el('table', { class: 'alternatives', 'aria-label': `Alternative models of report ${report.report_id}` },
        el('thead', {}, el('tr', {}, el('th', { scope: 'col' }, 'Model'),
                           el('th', { scope: 'col' }, 'Δv total (m/s)'), el('th', { scope: 'col' }, 'χ²'))),
        el('tbody', {}, ...alternatives.map((a) => el('tr', {},
            el('th', { scope: 'row' }, a.model), el('td', { class: 'number' }, fixed(a.dv_total_mps, 3)),
            el('td', { class: 'number' }, chi2Text(a.chi2)))))));
  } else {
    article.append(el('h5', {}, 'Alternative models'), el('p', {}, 'None were fitted.'));
  }

  const post = report.post_state;
  if (post) {
    const covariance = Array.isArray(post.covariance) && post.covariance.length === 21 ? post.covariance : null;
    const pairs = [
      ['Epoch', shortUtc(post.epoch)],
      ['Frame', post.frame ?? '–'],
      ['Position (km)', vectorText(post.position_km, 3)],
      ['Velocity (km/s)', vectorText(post.velocity_kms, 6)],
    ];
    if (covariance) {
      // km -> m and km/s -> m/s.
      pairs.push(['1σ position (m)', [0, 1, 2].map((k) => fixed(sigmaOfDiagonal(covariance, k, 1e3), 1)).join(', ')]);
      pairs.push(['1σ velocity (m/s)', [3, 4, 5].map((k) => fixed(sigmaOfDiagonal(covariance, k, 1e3), 4)).join(', ')]);
    }
    article.append(el('h5', {}, 'Post-burn state'), definitionList(pairs));
  }
  if (report.reentry) {
    article.append(el('h5', {}, 'Reentry'), el('pre', {}, JSON.stringify(report.reentry, null, 2)));
  }
  return article;
}

function renderObjectReports(objectId, reports) {
  const container = $('report-details');
  if (reports.length === 0) {
    container.replaceChildren(el('p', { class: 'message info' }, `No maneuver reports for ${objectId}.`));
    return;
  }
  const newestFirst = [...reports].sort((a, b) => (a.detected_between[1] < b.detected_between[1] ? 1 : -1));
  container.replaceChildren(...newestFirst.map(renderReport));
}

function renderTrack(answer, objectId) {
  if (answer.status === 404) {
    $('object-track').textContent = `argusd has no track for ${objectId}.`;
    return;
  }
  if (!answer.ok) {
    $('object-track').textContent = apiError(`/v1/objects/${objectId}/track`, answer);
    return;
  }
  const track = answer.body;
  const entry = view.catalog.get(objectId);
  const pending = entry && entry.pending ? ', a jump pending confirmation by the next OD' : '';
  $('object-track').textContent =
      `${track.accepted_count} ODs accepted, last OD ${shortUtc(track.last_od && track.last_od.epoch)}${pending}.`;
}

function drawPlot() {
  const data = view.plotData;
  if (!data) {
    return;
  }
  const container = $('residual-plot');
  if (data.residuals.length === 0) {
    container.replaceChildren();
    return;
  }
  renderResidualPlot(container, data.objectId, data.residuals, burnsOf(data.reports), { log: view.log });
}

async function refreshObject() {
  const objectId = view.objectId;
  const id = encodeURIComponent(objectId);
  const [track, residuals, reports] = await Promise.all([
    getJson(`/v1/objects/${id}/track`),
    getJson(`/v1/objects/${id}/residuals?limit=${RESIDUAL_LIMIT}`),
    getJson(`/v1/reports?object=${id}`),
  ]);
  if (objectId !== view.objectId) {
    return;  // the reader chose another object meanwhile
  }
  renderTrack(track, objectId);

  const reportsOk = reports.ok && Array.isArray(reports.body);
  const reportList = reportsOk ? reports.body : [];
  showMessage('object-message', reportsOk ? '' : `Reports unavailable: ${apiError('/v1/reports', reports)}.`,
              'error');
  let residualList = [];
  if (residuals.ok && residuals.body && Array.isArray(residuals.body.residuals)) {
    residualList = residuals.body.residuals;
    showMessage('residual-message', residualList.length ? ''
        : `No tested OD pairs for ${objectId} yet: a track needs two ODs before its first test.`);
  } else if (residuals.status === 404) {
    const reason = residuals.body && residuals.body.error ? ` (${residuals.body.error})` : '';
    showMessage('residual-message', `No residual history for ${objectId}${reason}.`);
  } else {
    showMessage('residual-message', apiError(`/v1/objects/${objectId}/residuals`, residuals), 'error');
  }
  const plotCount = residualList.length;
  $('plot-caption').textContent = plotCount
      ? `${plotCount} tested OD pair${plotCount === 1 ? '' : 's'}; ${burnsOf(reportList).length} burn${burnsOf(reportList).length === 1 ? '' : 's'} marked. Hover a point for its epochs and verdict.`
      : '';
  $('plot-figure').hidden = plotCount === 0;

  if (changed('plot', { objectId, residualList, reportList })) {
    view.plotData = { objectId, residuals: residualList, reports: reportList };
    drawPlot();
  }
  if (reportsOk && changed('object-reports', { objectId, reportList })) {
    renderObjectReports(objectId, reportList);
    bringReportIntoView();
  }
}

function bringReportIntoView() {
  for (const article of document.querySelectorAll('article.report')) {
    article.classList.toggle('chosen', article.dataset.reportId === view.reportId);
  }
  if (view.reportId) {
    const chosen = document.querySelector(`article.report[data-report-id="${CSS.escape(view.reportId)}"]`);
    if (chosen) {
      chosen.scrollIntoView({ block: 'nearest' });
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Polling and navigation

function setStatus(kind, text) {
  const status = $('status');
  status.textContent = text;
  status.className = `status ${kind}`;
}

function utcClock() {
  return new Date().toISOString().slice(11, 19);
}

let refreshing = null;
let refreshAgain = false;

// One refresh at a time; a request meanwhile (the reader chose an object) runs right after.
async function refresh() {
  if (refreshing) {
    refreshAgain = true;
    return refreshing;
  }
  refreshing = (async () => {
    try {
      const objectsAnswer = await getJson(`/v1/objects?limit=${CATALOG_LIMIT}`);
      let objects = [];
      if (objectsAnswer.ok && Array.isArray(objectsAnswer.body)) {
        objects = objectsAnswer.body;
        view.catalog = new Map(objects.map((o) => [o.object_id, o]));
        if (changed('catalog', objects)) {
          renderCatalog(objects, objects.length < CATALOG_LIMIT ? objects.length : Infinity);
        }
      } else {
        view.rendered.delete('catalog');
        $('catalog-body').replaceChildren();
        showMessage('catalog-message', `Catalog unavailable: ${apiError('/v1/objects', objectsAnswer)}.`, 'error');
      }
      const recent = await fetchRecentReports(objects);
      if (recent.error) {
        view.rendered.delete('reports');
        $('reports-body').replaceChildren();
        showMessage('reports-message', `Reports unavailable: ${recent.error}.`, 'error');
      } else if (changed('reports', recent.reports)) {
        renderRecentReports(recent.reports);
      }
      if (view.objectId) {
        await refreshObject();
      }
      setStatus('ok', `Connected to argusd; updated ${utcClock()} UTC, every ${POLL_INTERVAL_MS / 1000} s.`);
    } catch (error) {
      if (error instanceof ApiUnreachable) {
        setStatus('error', `API unreachable (${error.message}); retrying every ${POLL_INTERVAL_MS / 1000} s.`);
      } else {
        setStatus('error', `API error: ${error.message}; retrying every ${POLL_INTERVAL_MS / 1000} s.`);
      }
    } finally {
      refreshing = null;
      if (refreshAgain) {
        refreshAgain = false;
        refresh();
      }
    }
  })();
  return refreshing;
}

function readLocation() {
  const hash = new URLSearchParams(window.location.hash.slice(1));
  const objectId = hash.get('object');
  view.reportId = hash.get('report');
  if (objectId !== view.objectId) {
    view.objectId = objectId;
    view.plotData = null;
    view.rendered.delete('plot');
    view.rendered.delete('object-reports');
    $('residual-plot').replaceChildren();
    $('report-details').replaceChildren();
    $('object-track').textContent = '';
    $('plot-caption').textContent = '';
    showMessage('residual-message', objectId ? 'Loading…' : '');
    showMessage('object-message', '');
  }
  const section = $('object-section');
  section.hidden = !view.objectId;
  if (view.objectId) {
    $('object-heading').textContent = `Object ${view.objectId}`;
    for (const row of document.querySelectorAll('tr[data-object-id]')) {
      row.classList.toggle('chosen', row.dataset.objectId === view.objectId);
    }
  }
  bringReportIntoView();
}

function start() {
  $('find-form').addEventListener('submit', (event) => {
    event.preventDefault();
    const wanted = $('find-object').value.trim();
    if (wanted) {
      window.location.hash = new URLSearchParams({ object: wanted }).toString();
    }
  });
  for (const input of document.querySelectorAll('input[name="y-scale"]')) {
    input.addEventListener('change', () => {
      view.log = document.querySelector('input[name="y-scale"]:checked').value === 'log';
      drawPlot();
    });
  }
  $('close-object').addEventListener('click', () => {
    window.location.hash = '';
  });
  window.addEventListener('hashchange', () => {
    readLocation();
    refresh();
  });
  readLocation();
  refresh();
  setInterval(refresh, POLL_INTERVAL_MS);
}

start();
