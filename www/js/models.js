// The literature's models (issue 24) on the on-demand wasm module that the lab also uses
// (lab/: projectile_lab.js, loaded by js/lab.js on the first call): solve()'s `models`,
// a model's y(x) for the trajectory chart and the error map's cells. Loaded on first use
// (the models button, or the page's solve()).
import { loadLab } from "./lab.js";

/** solve().models for the launch `params` ({v0, theta0, k, g, h0}): each model's estimate by its key. */
export async function estimates(params) {
  return (await loadLab()).models(params);
}

/** [{key, path}]: every model, in the registry's order; `path` where it gives y(x). */
export async function modelList() {
  return (await loadLab()).modelList();
}

/** Model `key`'s y(x) for `params` at n + 1 points: [x0, y0, x1, y1, …] (metres; empty if none). */
export async function modelPath(params, key, n) {
  return (await loadLab()).modelPath(params, key, n);
}

/** The map's axes: {ratios, angles, models, quantities, perModel} (see lab/src/models.rs). */
export async function mapAxes(nRatio, nAngle) {
  return (await loadLab()).mapAxes(nRatio, nAngle);
}

/**
 * The map's cells, synchronously once loaded: (start, out) fills the Float64Array `out` in
 * place with the cells from `start` on and returns how many (lab/src/models.rs, mapCells).
 */
export async function cellSource(nRatio, nAngle) {
  const lab = await loadLab();
  return (start, out) => lab.mapCells(nRatio, nAngle, start, out);
}
