//! A heat map on the plotting layer of [`crate::master::output::figures`]: a value over two categorical
//! axes (e.g. `arm26 explore`'s score over its two most influential assumptions), each
//! cell coloured on a sequential scale (viridis, five anchors, linear in between) and
//! labelled with its value; NaN cells stay grey. A colour bar to the right of the map gives
//! the scale, with ticks and a label. Written as `STEM.png` and `STEM.svg`.

use crate::master::output::figures::{
    self, FigureError, FigureErrorKind, DESC_SIZE, NOTE_SIZE, TICK_SIZE,
};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;
use std::path::Path;

/// Viridis at 0, ¼, ½, ¾ and 1.
const VIRIDIS: [(u8, u8, u8); 5] = [
    (68, 1, 84),
    (59, 82, 139),
    (33, 145, 140),
    (94, 201, 98),
    (253, 231, 37),
];

fn shade(v: f64, lo: f64, hi: f64) -> RGBColor {
    if !v.is_finite() {
        return RGBColor(200, 200, 200);
    }
    let x = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 }.clamp(0.0, 1.0) * 4.0;
    let k = (x.floor() as usize).min(3);
    let f = x - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    let mix = |p: u8, q: u8| (p as f64 + f * (q as f64 - p as f64)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The heat map: `values[row][column]` over `rows` (vertical axis, bottom to top) and
/// `columns` (horizontal axis).
pub struct HeatMap<'a> {
    /// Figure title.
    pub title: &'a str,
    /// Name of the horizontal axis.
    pub x_label: &'a str,
    /// Name of the vertical axis.
    pub y_label: &'a str,
    /// Level names along the horizontal axis.
    pub columns: &'a [String],
    /// Level names along the vertical axis.
    pub rows: &'a [String],
    /// One row of values per entry of `rows`, each as long as `columns`.
    pub values: &'a [Vec<f64>],
}

/// Draws `map` into `stem.png` and `stem.svg`. Errors: no cell, ragged rows, or the
/// files cannot be written.
pub fn heatmap_figure(stem: &Path, map: &HeatMap<'_>) -> Result<(), FigureError> {
    let png = figures::with_suffix(stem, "png");
    if map.rows.is_empty() || map.columns.is_empty() {
        return Err(FigureError {
            path: png,
            kind: FigureErrorKind::Empty("no cells".into()),
        });
    }
    if map.values.len() != map.rows.len() || map.values.iter().any(|r| r.len() != map.columns.len())
    {
        return Err(FigureError {
            path: png,
            kind: FigureErrorKind::Invalid(format!(
                "{} rows × {} columns of labels, values {:?}",
                map.rows.len(),
                map.columns.len(),
                map.values.iter().map(Vec::len).collect::<Vec<_>>()
            )),
        });
    }
    let size = (
        (260 + COLOUR_BAR_AREA + 110 * map.columns.len() as u32).clamp(900, 1950),
        (220 + 70 * map.rows.len()).clamp(500, 1400) as u32,
    );
    figures::render(stem, size, |r| draw(r, map), |r| draw(r, map))
}

/// Width of the strip right of the map that holds the colour bar, its ticks and label.
const COLOUR_BAR_AREA: u32 = 150;
/// Width of the colour bar itself, and its distance from the map.
const COLOUR_BAR_WIDTH: i32 = 24;
const COLOUR_BAR_GAP: i32 = 28;

/// The label of the colour bar: what the title says is mapped ("Best score by a and b"
/// gives "Best score"), else "value".
fn scale_label(title: &str) -> String {
    match title.split_once(" by ") {
        Some((what, _)) if !what.trim().is_empty() => what.trim().to_string(),
        _ => "value".into(),
    }
}

/// The colour bar for values `lo..=hi` to the right of the plotting area that spans
/// `top..bottom` (backend pixels) and ends at `right`: the scale from `lo` at the bottom to
/// `hi` at the top, a black frame, ticks with values, and `label` along it.
fn colour_bar<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    (right, top, bottom): (i32, i32, i32),
    lo: f64,
    hi: f64,
    label: &str,
) -> Result<(), String> {
    let base = root.get_base_pixel();
    let (x0, x1) = (
        right + COLOUR_BAR_GAP - base.0,
        right + COLOUR_BAR_GAP + COLOUR_BAR_WIDTH - base.0,
    );
    let (top, bottom) = (top - base.1, bottom - base.1);
    let height = (bottom - top).max(1);
    let value_at = |y: i32| lo + (hi - lo) * (bottom - y) as f64 / height as f64;
    for y in top..=bottom {
        root.draw(&Rectangle::new(
            [(x0, y), (x1, y + 1)],
            shade(value_at(y), lo, hi).filled(),
        ))
        .map_err(figures::text)?;
    }
    root.draw(&Rectangle::new([(x0, top), (x1, bottom + 1)], BLACK))
        .map_err(figures::text)?;
    let range = if hi > lo { lo..hi } else { lo - 0.5..lo + 0.5 };
    let ticks = figures::Ticks::new(&range, 6);
    let points = if hi > lo {
        RangedCoordf64::from(range.clone()).key_points(6)
    } else {
        vec![lo]
    };
    let style = figures::font(TICK_SIZE).pos(Pos::new(HPos::Left, VPos::Center));
    let mut widest = 0;
    for v in points {
        let y = if hi > lo {
            bottom - ((v - lo) / (hi - lo) * height as f64).round() as i32
        } else {
            (top + bottom) / 2
        };
        root.draw(&PathElement::new(vec![(x1, y), (x1 + 5, y)], BLACK))
            .map_err(figures::text)?;
        let text = ticks.format(v);
        widest = widest.max(root.estimate_text_size(&text, &style).map_or(0, |s| s.0));
        root.draw(&Text::new(text, (x1 + 8, y), style.clone()))
            .map_err(figures::text)?;
    }
    let desc = figures::font(DESC_SIZE)
        .transform(FontTransform::Rotate90)
        .pos(Pos::new(HPos::Center, VPos::Center));
    root.draw(&Text::new(
        label.to_string(),
        (x1 + 8 + widest as i32 + 22, (top + bottom) / 2),
        desc,
    ))
    .map_err(figures::text)?;
    Ok(())
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, m: &HeatMap<'_>) -> Result<(), String> {
    root.fill(&WHITE).map_err(figures::text)?;
    let body = figures::titled(root, m.title)?;
    let (map_area, _) =
        body.split_horizontally(body.dim_in_pixel().0.saturating_sub(COLOUR_BAR_AREA));
    let finite = m.values.iter().flatten().copied().filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let (nc, nr) = (m.columns.len(), m.rows.len());
    let mut chart = ChartBuilder::on(&map_area)
        .margin(16)
        .x_label_area_size(70)
        .y_label_area_size(110)
        .build_cartesian_2d(0.0..nc as f64, 0.0..nr as f64)
        .map_err(figures::text)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(0)
        .y_labels(0)
        .x_desc(m.x_label)
        .y_desc(m.y_label)
        .axis_desc_style(figures::font(DESC_SIZE))
        .axis_style(BLACK)
        .draw()
        .map_err(figures::text)?;
    let mut cells = Vec::new();
    let mut notes = Vec::new();
    for (r, row) in m.values.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            let (x, y) = (c as f64, r as f64);
            cells.push(Rectangle::new(
                [(x, y), (x + 1.0, y + 1.0)],
                shade(v, lo, hi).filled(),
            ));
            let dark = v.is_finite() && (v - lo) < 0.6 * (hi - lo);
            let colour: &'static RGBColor = if dark { &WHITE } else { &BLACK };
            let label = if v.is_finite() {
                format!("{v:.2}")
            } else {
                "–".into()
            };
            notes.push(Text::new(
                label,
                (x + 0.5, y + 0.5),
                figures::font(NOTE_SIZE)
                    .color(colour)
                    .pos(Pos::new(HPos::Center, VPos::Center)),
            ));
        }
    }
    chart.draw_series(cells).map_err(figures::text)?;
    chart.draw_series(notes).map_err(figures::text)?;
    let tick = figures::font(TICK_SIZE);
    for (c, name) in m.columns.iter().enumerate() {
        let (px, py) = chart.backend_coord(&(c as f64 + 0.5, 0.0));
        root.draw(&Text::new(
            name.clone(),
            (px, py + 8),
            tick.clone().pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(figures::text)?;
    }
    for (r, name) in m.rows.iter().enumerate() {
        let (px, py) = chart.backend_coord(&(0.0, r as f64 + 0.5));
        root.draw(&Text::new(
            name.clone(),
            (px - 8, py),
            tick.clone().pos(Pos::new(HPos::Right, VPos::Center)),
        ))
        .map_err(figures::text)?;
    }
    if lo <= hi {
        let (right, top) = chart.backend_coord(&(nc as f64, nr as f64));
        let (_, bottom) = chart.backend_coord(&(nc as f64, 0.0));
        colour_bar(root, (right, top, bottom), lo, hi, &scale_label(m.title))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_runs_from_the_lowest_to_the_highest_value() {
        assert_eq!(shade(0.0, 0.0, 1.0), RGBColor(68, 1, 84));
        assert_eq!(shade(1.0, 0.0, 1.0), RGBColor(253, 231, 37));
        assert_eq!(shade(0.5, 0.0, 1.0), RGBColor(33, 145, 140));
        assert_eq!(shade(f64::NAN, 0.0, 1.0), RGBColor(200, 200, 200));
    }

    #[test]
    fn the_colour_bar_is_labelled_with_what_the_title_maps() {
        assert_eq!(scale_label("Best score by a and b"), "Best score");
        assert_eq!(scale_label("scores"), "value");
    }

    #[test]
    fn ragged_values_are_refused_with_their_shape() {
        let cols = vec!["a".to_string(), "b".to_string()];
        let rows = vec!["x".to_string()];
        let values = vec![vec![1.0]];
        let e = heatmap_figure(
            Path::new("/nonexistent/h"),
            &HeatMap {
                title: "t",
                x_label: "x",
                y_label: "y",
                columns: &cols,
                rows: &rows,
                values: &values,
            },
        )
        .expect_err("ragged");
        assert!(e.to_string().contains("1 rows × 2 columns"), "{e}");
    }
}
