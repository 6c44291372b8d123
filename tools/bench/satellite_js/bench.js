// satellite.js side of tools/bench/sgp4_compare.sh: the same measurement as sgp4_bench.cpp, on
// the same TLE file and times, single-threaded.
//   node bench.js TLE_FILE START_MIN STOP_MIN STEP_MIN [MIN_SECONDS]
// Prints one line: "satellite.js <version> init_per_s=<n> prop_per_s=<n> checksum=<x>".
import { readFileSync } from 'node:fs';
import * as satellite from 'satellite.js';

const [file, startArg, stopArg, stepArg, minArg] = process.argv.slice(2);
if (!file || stepArg === undefined) {
  console.error('usage: node bench.js TLE_FILE START_MIN STOP_MIN STEP_MIN [MIN_SECONDS]');
  process.exit(2);
}
const start = Number(startArg);
const stop = Number(stopArg);
const step = Number(stepArg);
const minSeconds = minArg === undefined ? 1.0 : Number(minArg);

// Line pairs: a line starting "1 " followed by one starting "2 " (name lines are skipped).
const lines = readFileSync(file, 'utf8').split(/\r?\n/);
const sets = [];
for (let i = 0; i + 1 < lines.length; ++i) {
  if (lines[i].startsWith('1 ') && lines[i + 1].startsWith('2 ')) {
    sets.push([lines[i].slice(0, 69), lines[i + 1].slice(0, 69)]);
    ++i;
  }
}
// Times exactly as sgp4_bench.cpp builds them: start + k * step, stop last.
const times = [];
for (let k = 0; ; ++k) {
  const t = start + k * step;
  if (t >= stop - 1e-9 * step) {
    times.push(stop);
    break;
  }
  times.push(t);
}

const now = () => Number(process.hrtime.bigint()) * 1e-9;
let checksum = 0;

// Each phase runs untimed first (WARMUP_S) so that V8 has compiled the hot code; sgp4_bench.cpp
// does the same warm-up for fairness.
const warmupSeconds = 1.0;
function runFor(seconds, body) {
  let count = 0;
  const begin = now();
  let spent = 0;
  while (spent < seconds) {
    count += body();
    spent = now() - begin;
  }
  return count / spent;
}

// Initialisations: twoline2satrec = parse + sgp4init (the same work as parse_tle + Sgp4 there).
// Rounds of at least 1000 initialisations, so that reading the clock costs nothing.
const initRepeats = Math.max(1, Math.ceil(1000 / sets.length));
const initRound = () => {
  for (let r = 0; r < initRepeats; ++r) {
    for (const [l1, l2] of sets) {
      const satrec = satellite.twoline2satrec(l1, l2);
      checksum += satrec.no;
    }
  }
  return initRepeats * sets.length;
};
runFor(warmupSeconds, initRound);
const initPerS = runFor(minSeconds, initRound);

// Propagations: every set at every time, objects initialised beforehand.
const satrecs = sets.map(([l1, l2]) => satellite.twoline2satrec(l1, l2));
const propRound = () => {
  for (const satrec of satrecs) {
    for (const t of times) {
      const pv = satellite.sgp4(satrec, t);
      if (pv && pv.position) checksum += pv.position.x;
    }
  }
  return satrecs.length * times.length;
};
runFor(warmupSeconds, propRound);
const propPerS = runFor(minSeconds, propRound);

// The package's "exports" hide package.json from import; read the installed file.
const version = JSON.parse(
  readFileSync(new URL('./node_modules/satellite.js/package.json', import.meta.url), 'utf8'),
).version;
console.log(
  `satellite.js ${version} (node ${process.version}) sets=${sets.length} times=${times.length} ` +
    `init_per_s=${initPerS.toFixed(0)} prop_per_s=${propPerS.toFixed(0)} checksum=${checksum.toExponential(6)}`,
);
