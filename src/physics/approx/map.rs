//! Where each model holds: its relative error against the exact quadrature
//! over the sliders' plane, V0 sqrt(k) from sqrt(1e-5) = 0.0032 to
//! 300 sqrt(0.1) = 94.9 (log-spaced) and theta0 from 0.5 to 89.5 deg, from the
//! ground. There every relative error depends on V0 sqrt(k) and theta0 alone
//! (lengths scale as 1/(g k), times as 1/sqrt(g k)), so one map covers every
//! v0, k and g. `cargo xtask figures` computes the maps once ([`Map::new`],
//! natively, on two threads); the page computes its one map at a time cell
//! by cell in the on-demand wasm module ([`cell`], `lab/`'s `mapCells`).
//!
//! [`Map::new`] solves each cell once by the exact model and by every model
//! of [`MODELS`]; [`Map::table`] is the table of docs/physics.md (each
//! model's worst error, where, and the domain within 1 %), written by the
//! same `cargo xtask figures` that draws the maps, so `figures --check` fails
//! when either is stale.

use super::{Estimate, Quantity, MODELS};
use crate::physics::exact::Exact;
use crate::physics::params::Launch;

/// The sliders' V0 sqrt(k): 1 m/s at k = 1e-5 to 300 m/s at k = 0.1.
pub const RATIO_RANGE: (f64, f64) = (0.003_162_277_660_168_379_5, 94.868_329_805_051_38);
/// The maps' theta0, degrees: cell centres 0.5, 1.5, ..., 89.5.
pub const THETA0_RANGE: (f64, f64) = (0.5, 89.5);

/// The error levels the maps draw as contours: 0.1 %, 1 %, 5 %.
pub const CONTOURS: [f64; 3] = [0.001, 0.01, 0.05];

/// One cell: the launch and what each model and the exact model give.
#[derive(Debug, Clone)]
pub struct Cell {
    /// V0 sqrt(k).
    pub ratio: f64,
    /// theta0, degrees.
    pub theta0: f64,
    /// The exact L, H, T, x_as (in [`Quantity::ALL`]'s order).
    pub exact: [f64; 4],
    /// Each model's estimate, in [`MODELS`]' order.
    pub models: Vec<Estimate>,
}

/// The plane of cells, `ratios.len()` columns by `angles.len()` rows.
#[derive(Debug, Clone)]
pub struct Map {
    /// The columns' V0 sqrt(k), log-spaced over [`RATIO_RANGE`].
    pub ratios: Vec<f64>,
    /// The rows' theta0, degrees, evenly spaced over [`THETA0_RANGE`].
    pub angles: Vec<f64>,
    /// Row-major: `cells[j * ratios.len() + i]`.
    pub cells: Vec<Cell>,
    /// The exact best angle at each column's V0 sqrt(k), degrees.
    pub best: Vec<f64>,
}

/// `n` points from `lo` to `hi`, log-spaced if `log`.
pub fn axis(n: usize, (lo, hi): (f64, f64), log: bool) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let s = i as f64 / (n - 1).max(1) as f64;
            if log {
                lo * (hi / lo).powf(s)
            } else {
                lo + (hi - lo) / (n - 1).max(1) as f64 * i as f64
            }
        })
        .collect()
}

/// One cell of the map: the launch (V0 sqrt k, theta0 degrees) at k = g = 1
/// solved exactly and by every model; `None` outside the accepted domain.
pub fn cell(ratio: f64, theta0: f64) -> Option<Cell> {
    let launch = Launch::new(ratio, theta0, 1.0, 1.0).ok()?;
    let e = Exact::new(&launch);
    let exact = Quantity::ALL.map(|q| q.exact(&e));
    Some(Cell {
        ratio,
        theta0,
        exact,
        models: MODELS.iter().map(|m| m.estimate(&launch)).collect(),
    })
}

impl Cell {
    /// Model `m`'s relative error in `q` here, and whether the value is
    /// valid (claimed, not broken); `None` where it gives no value.
    pub fn error(&self, m: usize, q: Quantity) -> Option<(f64, bool)> {
        let exact = self.exact[Quantity::ALL.iter().position(|&p| p == q)?];
        let (v, valid) = self.models[m].value(q)?;
        Some((((v - exact) / exact).abs(), valid))
    }
}

impl Map {
    /// The map of `n_ratio` by `n_angle` cells (on two threads; natively).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn new(n_ratio: usize, n_angle: usize) -> Map {
        use crate::physics::Trajectory;
        let ratios = axis(n_ratio, RATIO_RANGE, true);
        let angles = axis(n_angle, THETA0_RANGE, false);
        let points: Vec<(f64, f64)> = angles
            .iter()
            .flat_map(|&th| ratios.iter().map(move |&r| (r, th)))
            .collect();
        let half = points.len() / 2;
        let solve = |ps: &[(f64, f64)]| -> Vec<Cell> {
            ps.iter().filter_map(|&(r, th)| cell(r, th)).collect()
        };
        let (mut cells, rest) = std::thread::scope(|s| {
            let other = s.spawn(|| solve(&points[half..]));
            let first = solve(&points[..half]);
            (first, other.join().unwrap_or_default())
        });
        cells.extend(rest);
        let best = ratios
            .iter()
            .map(|&r| {
                Launch::new(r, 45.0, 1.0, 1.0).map_or(f64::NAN, |l| {
                    crate::physics::optimum::best(&l, |l| Exact::new(l).impact().x).theta0
                })
            })
            .collect();
        Map {
            ratios,
            angles,
            cells,
            best,
        }
    }

    /// The cell of column `i`, row `j`.
    pub fn at(&self, i: usize, j: usize) -> &Cell {
        &self.cells[j * self.ratios.len() + i]
    }

    /// Model `m`'s relative error in `q` at a cell, and whether the value
    /// is valid there (claimed, not broken); `None` where it gives no value.
    pub fn error(&self, m: usize, q: Quantity, c: &Cell) -> Option<(f64, bool)> {
        c.error(m, q)
    }

    /// Whether model `m`'s `q` breaks at the cell.
    pub fn breaks(&self, m: usize, q: Quantity, c: &Cell) -> bool {
        c.models[m].breaks.contains(&q)
    }

    /// The table's rows: every model and quantity it gives.
    pub fn table(&self) -> Vec<Row> {
        let mut rows = Vec::new();
        for m in 0..MODELS.len() {
            for q in Quantity::ALL {
                if self.cells.iter().all(|c| q.of(&c.models[m]).is_none()) {
                    continue;
                }
                rows.push(self.row(m, q));
            }
            if self.cells.iter().any(|c| c.models[m].best_theta0.is_some()) {
                rows.push(self.best_row(m));
            }
        }
        rows
    }

    fn row(&self, m: usize, q: Quantity) -> Row {
        let model = MODELS[m];
        let mut worst = (0.0, 0.0, 0.0);
        let mut claimed_worst: Option<f64> = None;
        let (mut within, mut broken) = (0usize, 0usize);
        let mut col_ok = vec![true; self.ratios.len()];
        for (n, c) in self.cells.iter().enumerate() {
            let i = n % self.ratios.len();
            if self.breaks(m, q, c) {
                broken += 1;
                col_ok[i] = false;
                continue;
            }
            let Some((err, _)) = self.error(m, q, c) else {
                col_ok[i] = false;
                continue;
            };
            if err > worst.0 {
                worst = (err, c.ratio, c.theta0);
            }
            if err <= 0.01 {
                within += 1;
            } else {
                col_ok[i] = false;
            }
            if c.models[m].claimed {
                claimed_worst = Some(claimed_worst.map_or(err, |w: f64| w.max(err)));
            }
        }
        let below = col_ok.iter().take_while(|&&ok| ok).count();
        Row {
            model: model.label(),
            quantity: q.symbol(),
            worst,
            within_share: within as f64 / self.cells.len() as f64,
            within_below: below.checked_sub(1).map(|i| self.ratios[i]),
            broken_share: broken as f64 / self.cells.len() as f64,
            claim: model.claim(),
            claimed_worst,
        }
    }

    fn best_row(&self, m: usize) -> Row {
        let model = MODELS[m];
        let n = self.ratios.len();
        // theta0 does not matter: the first row's estimates, one per column.
        let errs: Vec<f64> = (0..n)
            .map(|i| {
                let fit = self.at(i, 0).models[m].best_theta0.unwrap_or(f64::NAN);
                ((fit - self.best[i]) / self.best[i]).abs()
            })
            .collect();
        let (mut worst, mut within, mut claimed_worst) = ((0.0, 0.0, f64::NAN), 0, None);
        for (i, &e) in errs.iter().enumerate() {
            if e > worst.0 {
                worst = (e, self.ratios[i], f64::NAN);
            }
            if e <= 0.01 {
                within += 1;
            }
            if model.claimed(self.ratios[i], 45.0) {
                claimed_worst = Some(claimed_worst.map_or(e, |w: f64| w.max(e)));
            }
        }
        let below = errs.iter().take_while(|&&e| e <= 0.01).count();
        Row {
            model: model.label(),
            quantity: "best θ0",
            worst,
            within_share: within as f64 / n as f64,
            within_below: below.checked_sub(1).map(|i| self.ratios[i]),
            broken_share: 0.0,
            claim: model.claim(),
            claimed_worst,
        }
    }
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The model's label.
    pub model: &'static str,
    /// The quantity's symbol.
    pub quantity: &'static str,
    /// The worst relative error where the formula holds, and its V0 sqrt(k)
    /// and theta0 (degrees; NaN for the best angle, which has no theta0).
    pub worst: (f64, f64, f64),
    /// The share of the map's cells within 1 %.
    pub within_share: f64,
    /// The largest V0 sqrt(k) up to which every theta0 is within 1 %.
    pub within_below: Option<f64>,
    /// The share of cells where the formula breaks.
    pub broken_share: f64,
    /// The claim, as the model states it.
    pub claim: &'static str,
    /// The worst error inside the claim.
    pub claimed_worst: Option<f64>,
}

/// A relative error as the table prints it (natively only: the table is
/// documentation).
#[cfg(not(target_arch = "wasm32"))]
fn pct(v: f64) -> String {
    if v >= 10.0 {
        format!("{:.1e} %", 100.0 * v)
    } else {
        format!("{:.3} %", 100.0 * v)
    }
}

/// The table as Markdown, one row per model and quantity.
#[cfg(not(target_arch = "wasm32"))]
pub fn markdown(rows: &[Row]) -> String {
    let mut out = String::from(
        "| model | quantity | worst error (V0√k, θ0) | within 1 % | breaks | claim | worst inside the claim |\n\
         | --- | --- | --- | --- | --- | --- | --- |\n",
    );
    for r in rows {
        let at = if r.worst.2.is_nan() {
            format!("{:.4}", r.worst.1)
        } else {
            format!("{:.4}, {:.1}°", r.worst.1, r.worst.2)
        };
        let below = r.within_below.map_or("no column".to_string(), |b| {
            format!("all θ0 up to V0√k {b:.4}")
        });
        let broken = if r.broken_share > 0.0 {
            format!("{:.1} % of the map", 100.0 * r.broken_share)
        } else {
            "nowhere".to_string()
        };
        let claimed = r.claimed_worst.map_or("—".to_string(), pct);
        out.push_str(&format!(
            "| {} | {} | {} ({at}) | {:.1} % of the map; {below} | {broken} | {} | {claimed} |\n",
            r.model,
            r.quantity,
            pct(r.worst.0),
            100.0 * r.within_share,
            r.claim.replace('|', "\\|"),
        ));
    }
    out
}
