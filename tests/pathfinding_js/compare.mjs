// PathFinding.js (npm pathfinding 0.4.18, its AStarFinder and JumpPointFinder with octile costs
// and no corner cutting: DiagonalMovement.OnlyWhenNoObstacles, the Moving AI rule) as a foreign
// check of the planner's path costs: for every query of every Moving AI scenario given, the cost
// bilateral_planner --scen reports must equal PathFinding.js's A* and JPS costs (costs only:
// times across languages mean nothing). Prints one JSON line per map and a summary; exit 1 on
// any difference.
//   node compare.mjs BILATERAL_PLANNER SCEN_FILE...
import { spawnSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const PF = require("pathfinding");

const [planner, ...scens] = process.argv.slice(2);
if (!planner || scens.length === 0) {
  console.error("usage: node compare.mjs BILATERAL_PLANNER SCEN_FILE...");
  process.exit(2);
}

// A Moving AI map as PathFinding.js's matrix (0 walkable, 1 blocked; row 0 is the file's first).
function loadMap(path) {
  const lines = readFileSync(path, "utf8").split(/\r?\n/);
  const height = Number(lines.find((l) => l.startsWith("height")).split(/\s+/)[1]);
  const width = Number(lines.find((l) => l.startsWith("width")).split(/\s+/)[1]);
  const start = lines.indexOf("map") + 1;
  const matrix = [];
  for (let y = 0; y < height; ++y) {
    const row = lines[start + y];
    matrix.push([...row.slice(0, width)].map((c) => (c === "." || c === "G" || c === "S" ? 0 : 1)));
  }
  return { width, height, matrix };
}

// Octile cost of a path of points (consecutive points on one straight or diagonal line).
function cost(path) {
  let c = 0;
  for (let k = 1; k < path.length; ++k) {
    const dx = Math.abs(path[k][0] - path[k - 1][0]), dy = Math.abs(path[k][1] - path[k - 1][1]);
    c += Math.SQRT2 * Math.min(dx, dy) + Math.abs(dx - dy);
  }
  return c;
}

const opts = { diagonalMovement: PF.DiagonalMovement.OnlyWhenNoObstacles, heuristic: PF.Heuristic.octile };
let failed = 0, total = 0;
for (const scen of scens) {
  const mapName = readFileSync(scen, "utf8").split(/\r?\n/)[1].split("\t")[1];
  const mapPath = scen.slice(0, scen.lastIndexOf("/") + 1) + mapName.split("/").pop();
  const map = loadMap(mapPath);
  const grid = new PF.Grid(map.width, map.height, map.matrix);
  // bilateral_planner exits 1 when a length differs from the scenario's optimum: its lines are
  // compared all the same (that is what this check is for).
  const run = spawnSync(planner, ["--scen", scen], { encoding: "utf8", maxBuffer: 1 << 26 });
  if (run.error) throw run.error;
  if (run.signal || (run.status !== 0 && run.status !== 1))
    throw new Error(`bilateral_planner --scen ${scen} ended with ${run.signal || "exit " + run.status}: ${run.stderr}`);
  const out = run.stdout;
  const queries = out.split("\n").filter((l) => /^\d+\t\(/.test(l));
  const expected = readFileSync(scen, "utf8").split(/\r?\n/).filter((l) => /^\d+\t/.test(l)).length;
  if (queries.length !== expected)
    throw new Error(`bilateral_planner printed ${queries.length} of the ${expected} queries of ${scen}`);
  let astarEqual = 0, jpsEqual = 0;
  const differences = [];
  for (const q of queries) {
    const m = q.match(/^(\d+)\t\((\d+),(\d+)\)->\((\d+),(\d+)\)\tstatus=(\w+)\tlength=([\d.]+)/);
    if (!m) throw new Error(`unreadable line of bilateral_planner: ${q}`);
    const [, id, sx, sy, gx, gy, status, length] = m;
    const ours = status === "reached" ? Number(length) : Infinity;
    const astarPath = new PF.AStarFinder(opts).findPath(+sx, +sy, +gx, +gy, grid.clone());
    const a = astarPath.length ? cost(astarPath) : Infinity;  // [] is "no path"
    const jpsPath = new PF.JumpPointFinder(opts).findPath(+sx, +sy, +gx, +gy, grid.clone());
    const j = jpsPath.length ? cost(jpsPath) : Infinity;
    const same = (x, y) => Math.abs(x - y) < 1e-6 * Math.max(1, y);
    if (same(ours, a)) ++astarEqual;
    if (same(ours, j)) ++jpsEqual;
    if (!same(ours, a) || !same(ours, j)) differences.push({ id: +id, ours, pf_astar: a, pf_jps: j });
  }
  total += queries.length;
  const ok = queries.length > 0 && astarEqual === queries.length && jpsEqual === queries.length;
  if (!ok) ++failed;
  console.log(JSON.stringify({ map: mapName, queries: queries.length, equal_pf_astar: astarEqual,
                               equal_pf_jps: jpsEqual, differences: differences.slice(0, 5) }));
}
console.log(JSON.stringify({ maps: scens.length, queries: total, maps_differing: failed }));
process.exit(failed ? 1 : 0);
