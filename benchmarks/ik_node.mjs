// ik.js under Node for benchmarks/bench_ik.py: stdin {ik, model, problems: [{target, options}],
// repeat, warmup}; stdout {node, results: [{theta, reason, iterations}], ms: [median ms of each
// problem's `repeat` solves]}. The clock is process.hrtime around each single solve.
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";

const input = JSON.parse(readFileSync(0, "utf8"));
const ik = await import(pathToFileURL(input.ik).href);
const solveOne = (p) => ik.solve(input.model, p.target, p.options || {});
for (let w = 0; w < (input.warmup ?? 3); w++) for (const p of input.problems) solveOne(p);  // JIT warm-up
const results = [], ms = [];
for (const p of input.problems) {
  const ts = [];
  let r;
  for (let k = 0; k < (input.repeat || 1); k++) {
    const t0 = process.hrtime.bigint();
    r = solveOne(p);
    ts.push(Number(process.hrtime.bigint() - t0) / 1e6);
  }
  ts.sort((a, b) => a - b);
  ms.push(ts[Math.floor(ts.length / 2)]);
  results.push({ theta: r.theta, reason: r.reason, iterations: r.iterations });
}
process.stdout.write(JSON.stringify({ node: process.version, results, ms }));
