// Runs a batch of solves through ik.js for tests/test_ik_js.py (and benchmarks/bench_ik.py):
// stdin one JSON document {ik: path of ik.js, models: {id: page_model}, problems: [{model, target,
// options}], repeat?}; stdout one JSON list, per problem {theta, reason, iterations, errors, error} or
// {fail, kind}. Non-finite numbers travel as the strings "NaN", "Infinity", "-Infinity".
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";

const NONFINITE = { NaN: NaN, Infinity: Infinity, "-Infinity": -Infinity };
const revive = (v) => (Array.isArray(v) ? v.map(revive) : typeof v === "string" && v in NONFINITE ? NONFINITE[v] : v);
const input = JSON.parse(readFileSync(0, "utf8"));
const ik = await import(pathToFileURL(input.ik).href);
const keep = (v) => (Number.isFinite(v) ? v : String(v));
const out = [];
const t0 = process.hrtime.bigint();
for (let r = 0; r < (input.repeat || 1); r++) {
  for (const p of input.problems) {
    let res;
    try {
      const s = ik.solve(input.models[p.model], revive(p.target), Object.fromEntries(Object.entries(p.options || {}).map(([k, v]) => [k, revive(v)])));
      res = { theta: s.theta, reason: s.reason, iterations: s.iterations, errors: s.errors.map(keep), error: keep(s.error) };
    } catch (exc) {
      if (!(exc instanceof ik.IKError)) throw exc;
      res = { fail: exc.message, kind: exc.kind };
    }
    if (r === 0) out.push(res);
  }
}
const seconds = Number(process.hrtime.bigint() - t0) / 1e9;
process.stdout.write(JSON.stringify({ results: out, seconds }));
