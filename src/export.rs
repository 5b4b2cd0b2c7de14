//! Data export for lab reports: the trajectory as CSV.

use crate::digits::fixed;
use crate::physics::vacuum::Vacuum;
use crate::physics::Models;
use crate::schema::{Param, Values};

/// The header of the vacuum CSV: no drag, so no second model.
pub const VACUUM_CSV_HEADER: &str = "t_s,x_m,y_m,V_m_per_s,theta_deg";

/// The drag-free flight (no air): 201 rows evenly spaced in time, launch to impact.
pub fn vacuum_csv(v: &Vacuum) -> String {
    let mut out = String::from(VACUUM_CSV_HEADER);
    out.push('\n');
    for s in v.samples(200) {
        row(
            &mut out,
            s.map(|a| if a.abs() < 1e-12 { 0.0 } else { a + 0.0 }),
        );
    }
    out
}

/// The CSV header: RK4 columns, then the analytic model at the same theta.
pub const CSV_HEADER: &str =
    "t_s,x_m,y_m,V_m_per_s,theta_deg,analytic_x_m,analytic_y_m,analytic_t_s";

/// The RK4 trajectory, one row per step, with the analytic (10) x, y, t at the
/// same theta. One header line, then only numbers.
///
/// # Examples
/// ```
/// use projectile_widget::{export::trajectory_csv, physics::{Launch, Models}};
/// let csv = trajectory_csv(&Models::new(&Launch::figure_4()));
/// assert!(csv.lines().count() > 200);
/// assert!(csv.starts_with("t_s,x_m"));
/// ```
pub fn trajectory_csv(models: &Models) -> String {
    let samples = &models.numeric.samples;
    let mut out = String::with_capacity(96 * (samples.len() + 1));
    out.push_str(CSV_HEADER);
    out.push('\n');
    for s in samples {
        // `+ 0.0` turns -0.0 into 0.0; tiny negatives are rounding (the
        // analytic t at theta0 is -1e-17) and print as 0.
        let a = models
            .analytic
            .state(s.theta)
            .map(|v| if v.abs() < 1e-12 { 0.0 } else { v + 0.0 });
        row(
            &mut out,
            [s.t, s.x, s.y, s.v, s.theta.to_degrees(), a[0], a[1], a[2]],
        );
    }
    out
}

/// One CSV line: the values with 6 decimals (`{:.6}`), comma-separated.
fn row<const N: usize>(out: &mut String, values: [f64; N]) {
    for (i, v) in values.into_iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        out.push_str(&fixed(v, 6));
    }
    out.push('\n');
}

/// The download name, e.g. `trajectory-v0-120-theta0-45.csv`, and
/// `trajectory-v0-120-theta0-45-h0-50.csv` from a height.
pub fn csv_file_name(models: &Models) -> String {
    file_name("trajectory", models.launch.values())
}

/// The download name of the vacuum CSV: `trajectory-vacuum-v0-…`.
pub fn vacuum_csv_name(v: &Vacuum) -> String {
    file_name("trajectory-vacuum", v.values())
}

fn file_name(stem: &str, v: &Values) -> String {
    let height = if v[Param::H0] > 0.0 {
        format!("-h0-{}", compact(v[Param::H0]))
    } else {
        String::new()
    };
    format!(
        "{stem}-v0-{}-theta0-{}{height}.csv",
        compact(v[Param::V0]),
        compact(v[Param::Theta0])
    )
}

fn compact(v: f64) -> String {
    let s = fixed(v, 3);
    s.trim_end_matches('0')
        .trim_end_matches('.')
        .replace('.', "_")
}
