//! Where there is no air (rho = 0 in ball mode): the trajectory chart draws the
//! parabola of `physics::vacuum` with its apex and impact, and every drag chart
//! says why it has nothing to draw.

use super::text::Text;
use super::trajectory::{xy_axes, Frame};
use super::Dashes;
use super::{legend, Style, Swatch};
use crate::physics::vacuum::Vacuum;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Draws the vacuum parabola from the launch to the ground (y = -h0), and
/// returns where the plotting area is.
pub fn draw<DB: Dashes>(
    root: &DrawingArea<DB, Shift>,
    v: &Vacuum,
    style: &Style,
    text: &Text,
) -> Result<Frame, DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&style.background())?;
    let narrow = style.narrow(root);
    let (apex, impact) = (v.apex(), v.impact());
    let ground = -v.values()[crate::schema::Param::H0];
    let cliff = ground < 0.0;
    let path: Vec<(f64, f64)> = v.samples(200).iter().map(|s| (s[1], s[2])).collect();
    let x_max = impact.x.max(1e-9);
    let span_y = apex.y - ground;
    let xr = if cliff { -0.04 * x_max } else { 0.0 }..x_max * 1.06;
    let yr = (ground - 0.08 * span_y)..(apex.y + 0.15 * span_y.max(1e-9));
    let (fg, muted, line) = (style.foreground(), style.muted(), style.numeric());
    let mut entries = vec![
        (
            text.get("chart.vacuum.parabola").to_string(),
            Swatch::Line(line, 2.5),
        ),
        (
            text.fill("chart.trajectory.apex", &[("h", &text.num(apex.y, 1))]),
            Swatch::Triangle(fg),
        ),
        (
            text.fill("chart.trajectory.impact", &[("l", &text.num(impact.x, 1))]),
            Swatch::Cross(fg),
        ),
    ];
    if cliff {
        entries.push((
            text.fill("chart.trajectory.ground", &[("h", &text.num(-ground, 1))]),
            Swatch::Line(muted, 3.0),
        ));
    }
    let area = legend(root, style, &entries)?;
    let mut chart = xy_axes(&area, (style, text), narrow, (&xr, &yr), ground)?;
    chart.draw_series(LineSeries::new(path, style.line(line, 2.5)))?;
    let marker = style.px(6.0) as i32;
    chart.draw_series(std::iter::once(TriangleMarker::new(
        (apex.x, apex.y),
        marker,
        fg.filled(),
    )))?;
    chart.draw_series(std::iter::once(Cross::new(
        (impact.x, ground),
        marker,
        style.line(fg, 2.0),
    )))?;
    let (px, py) = chart.plotting_area().get_pixel_range();
    root.present()?;
    Ok(Frame {
        px,
        py,
        x: xr,
        y: yr,
    })
}

/// A drag chart with no air: a centred title and why it is empty, wrapped to the width.
pub fn notice<DB: Dashes>(
    root: &DrawingArea<DB, Shift>,
    style: &Style,
    text: &Text,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&style.background())?;
    let (w, h) = root.dim_in_pixel();
    let size = if style.narrow(root) { 13.0 } else { 15.0 };
    let centred = Pos::new(HPos::Center, VPos::Center);
    let (fg, muted) = (style.foreground(), style.muted());
    let title = style.font(size + 2.0).color(&fg).pos(centred);
    let body = style.font(size).color(&muted).pos(centred);
    // Greedy word wrap to 85 % of the width.
    let max = 0.85 * w as f64;
    let mut lines: Vec<String> = Vec::new();
    for word in text.get("chart.noair.text").split_whitespace() {
        let grown = match lines.last() {
            Some(line) => format!("{line} {word}"),
            None => word.to_string(),
        };
        let fits = root.estimate_text_size(&grown, &body)?.0 as f64 <= max;
        match lines.last_mut() {
            Some(line) if fits => *line = grown,
            _ => lines.push(word.to_string()),
        }
    }
    let step = style.px(size * 1.45) as i32;
    let cx = w as i32 / 2;
    let top = h as i32 / 2 - step * (lines.len() as i32) / 2;
    root.draw(&plotters::element::Text::new(
        text.get("chart.noair.title").to_string(),
        (cx, top - step / 2),
        title,
    ))?;
    for (i, line) in lines.into_iter().enumerate() {
        root.draw(&plotters::element::Text::new(
            line,
            (cx, top + step / 2 + step * i as i32 + step / 3),
            body.clone(),
        ))?;
    }
    root.present()?;
    Ok(())
}
