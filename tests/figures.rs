//! The figure module draws real PNG and SVG files, with text, and survives bad data.

use std::fs;
use std::path::{Path, PathBuf};

use arm26::master::output::figures::{
    bar_figure, distinct_styles, line_figure, place_legend, plot_pixel, scatter_figure,
    title_layout, Band, Bar, Dash, FigureErrorKind, Panel, Point, Series, Style,
};
use arm26::master::output::heatmap::{heatmap_figure, HeatMap};

/// A fresh directory for one test's figures.
fn out_dir(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("figures")
        .join(test);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// A decoded PNG: width, height and RGB pixels.
struct Image {
    width: usize,
    height: usize,
    rgb: Vec<[u8; 3]>,
}

impl Image {
    fn load(path: &Path) -> Image {
        let decoder = png::Decoder::new(fs::File::open(path).unwrap());
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!(info.bit_depth, png::BitDepth::Eight);
        let channels = match info.color_type {
            png::ColorType::Rgb => 3,
            png::ColorType::Rgba => 4,
            other => panic!("unexpected PNG colour type {other:?}"),
        };
        let rgb = buf[..info.buffer_size()]
            .chunks(channels)
            .map(|p| [p[0], p[1], p[2]])
            .collect();
        Image {
            width: info.width as usize,
            height: info.height as usize,
            rgb,
        }
    }

    /// Pixels in rows `rows` that satisfy `pred`.
    fn count(&self, rows: std::ops::Range<usize>, pred: impl Fn([u8; 3]) -> bool) -> usize {
        rows.flat_map(|r| (0..self.width).map(move |c| r * self.width + c))
            .filter(|&i| pred(self.rgb[i]))
            .count()
    }
}

fn dark(p: [u8; 3]) -> bool {
    p.iter().all(|&c| c < 90)
}

/// Both files exist and are more than a blank canvas; returns the SVG text and the PNG.
fn outputs(stem: &Path) -> (String, Image) {
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    let png_len = fs::metadata(&png).unwrap().len();
    let svg_len = fs::metadata(&svg).unwrap().len();
    assert!(
        png_len > 10_000,
        "{} is only {png_len} bytes",
        png.display()
    );
    assert!(svg_len > 5_000, "{} is only {svg_len} bytes", svg.display());
    (fs::read_to_string(&svg).unwrap(), Image::load(&png))
}

/// The SVG holds `label` as the content of a text element.
fn has_text(svg: &str, label: &str) -> bool {
    // plotters writes the text on its own line between the tags.
    svg.lines().any(|l| l.trim() == label) || svg.contains(&format!(">{label}<"))
}

fn series(label: &str, f: impl Fn(f64) -> f64, style: Style) -> Series {
    let x: Vec<f64> = (0..=200).map(|i| i as f64 * 0.01).collect();
    let y = x.iter().map(|&t| f(t)).collect();
    Series::new(label, x, y, style)
}

#[test]
fn line_figure_draws_a_grid_with_text_legends_and_gaps() {
    let dir = out_dir("line");
    let stem = dir.join("fig6");
    let mut gappy = series("with gaps", |t| (3.0 * t).cos(), Style::dashed(1));
    gappy.y[50] = f64::NAN;
    gappy.y[120] = f64::INFINITY;
    gappy.x[150] = f64::NEG_INFINITY;
    let ghost = Series::new(
        "all NaN",
        vec![0.0, 1.0],
        vec![f64::NAN, f64::NAN],
        Style::solid(3),
    );
    let panels = vec![
        Panel {
            title: "A  elbow angle".into(),
            x_label: "time (s)".into(),
            y_label: "angle (rad)".into(),
            series: vec![series("model", |t| (3.0 * t).sin(), Style::solid(0)), gappy],
            ..Panel::default()
        },
        Panel {
            title: "B  velocity".into(),
            x_label: "time (s)".into(),
            y_label: "velocity (rad/s)".into(),
            series: vec![
                series("fast", |t| t * t, Style::solid(2)),
                series("slow", |t| 0.5 * t, Style::dotted(4)),
            ],
            ..Panel::default()
        },
        Panel {
            title: "C  flat".into(),
            x_label: "time (s)".into(),
            y_label: "activation".into(),
            series: vec![series("constant", |_| 0.25, Style::solid(5)), ghost],
            ..Panel::default()
        },
        Panel {
            title: "D  zero".into(),
            x_label: "time (s)".into(),
            y_label: "torque (N m)".into(),
            series: vec![series("zero", |_| 0.0, Style::dashed(0))],
            ..Panel::default()
        },
    ];
    line_figure(&stem, "Figure 6", &panels, 2).unwrap();
    let (svg, img) = outputs(&stem);
    assert_eq!((img.width, img.height), (1200, 900));
    for text in [
        "Figure 6",
        "A  elbow angle",
        "D  zero",
        "model",
        "with gaps",
        "all NaN",
        "slow",
        "time (s)",
        "velocity (rad/s)",
    ] {
        assert!(has_text(&svg, text), "SVG lacks the text {text:?}");
    }
    // Panel D's zero line gets a "0.0" tick, not plotters' "-0.0".
    assert!(has_text(&svg, "0.0") && !has_text(&svg, "-0.0"));
    // The font really rendered: the title band (top 60 rows) holds only the title.
    let title_ink = img.count(0..60, dark);
    assert!(
        title_ink > 300,
        "only {title_ink} dark pixels in the title band"
    );
    // Tick labels and axis descriptions also put ink below it, and the lines their colour.
    assert!(img.count(60..900, dark) > 5_000);
    let blue = img.count(60..900, |p| p == [31, 119, 180]);
    assert!(blue > 500, "only {blue} pixels of the first palette colour");
}

#[test]
fn line_figure_with_one_column_and_a_dotted_stem() {
    let dir = out_dir("column");
    let stem = dir.join("fig.6a");
    let p = Panel {
        title: "single".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        series: vec![series("s", |t| t, Style::solid(12))],
        ..Panel::default()
    };
    line_figure(&stem, "one", &[p.clone(), p.clone(), p], 1).unwrap();
    // The stem's dot is kept: fig.6a.png, not fig.png.
    let png = dir.join("fig.6a.png");
    let img = Image::load(&png);
    assert_eq!((img.width, img.height), (600, 60 + 3 * 420));
    assert!(dir.join("fig.6a.svg").exists());
}

#[test]
fn line_figure_survives_extreme_and_missing_data() {
    let dir = out_dir("extreme");
    let cases: Vec<(&str, Vec<f64>, Vec<f64>)> = vec![
        ("huge", vec![0.0, 1.0, 2.0], vec![-1e308, 1e308, f64::MAX]),
        ("tiny", vec![0.0, 1e-300, 2e-300], vec![1e-310, 2e-310, 0.0]),
        ("big flat", vec![1e15, 1e15, 1e15], vec![7e20, 7e20, 7e20]),
        ("single", vec![3.0], vec![4.0]),
        ("empty", vec![], vec![]),
        ("nan", vec![f64::NAN; 3], vec![f64::NAN; 3]),
    ];
    for (name, x, y) in cases {
        let panel = Panel {
            title: name.into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![Series::new(name, x, y, Style::solid(0))],
            ..Panel::default()
        };
        let stem = dir.join(name.replace(' ', "_"));
        line_figure(&stem, name, &[panel], 1).unwrap_or_else(|e| panic!("{name}: {e}"));
        let svg = fs::read_to_string(stem.with_extension("svg")).unwrap();
        assert!(has_text(&svg, name), "{name}: legend entry lost");
    }
}

#[test]
fn bar_figure_draws_grouped_bars_with_text() {
    let dir = out_dir("bar");
    let stem = dir.join("fig7a");
    let mut bars = Vec::new();
    for (g, group) in ["10 deg", "30 deg", "50 deg"].iter().enumerate() {
        for (l, label) in ["slow", "medium", "fast"].iter().enumerate() {
            bars.push(Bar {
                group: group.to_string(),
                label: label.to_string(),
                value: 0.6 + 0.1 * g as f64 + 0.15 * l as f64,
            });
        }
    }
    bars.push(Bar {
        group: "70 deg".into(),
        label: "slow".into(),
        value: -0.2,
    });
    bars.push(Bar {
        group: "70 deg".into(),
        label: "missing".into(),
        value: f64::NAN,
    });
    bar_figure(&stem, "Figure 7A", "velocity quotient", &bars).unwrap();
    let (svg, img) = outputs(&stem);
    for text in [
        "Figure 7A",
        "velocity quotient",
        "10 deg",
        "70 deg",
        "slow",
        "fast",
        "missing",
    ] {
        assert!(has_text(&svg, text), "SVG lacks the text {text:?}");
    }
    assert!(img.count(0..60, dark) > 300, "no title ink");
    // Bars of the second label are filled with the second palette colour.
    assert!(img.count(60..img.height, |p| p == [255, 127, 14]) > 2_000);
}

#[test]
fn scatter_figure_draws_labelled_points_with_error_bars() {
    let dir = out_dir("scatter");
    let stem = dir.join("fig5a");
    let points = vec![
        Point {
            label: "healthy".into(),
            x: 0.0,
            y: 0.0,
            x_err: None,
            y_err: None,
        },
        Point {
            label: "cerebellar".into(),
            x: -0.8,
            y: 2.5,
            x_err: Some(0.2),
            y_err: Some(-0.5),
        },
        Point {
            label: "delay 40 ms".into(),
            x: -0.3,
            y: 1.1,
            x_err: Some(f64::NAN),
            y_err: Some(0.3),
        },
        Point {
            label: "invalid".into(),
            x: f64::NAN,
            y: 1.0,
            x_err: None,
            y_err: None,
        },
    ];
    scatter_figure(
        &stem,
        "Figure 5A",
        "early velocity difference (rad/s)",
        "dysmetria difference (deg)",
        &points,
    )
    .unwrap();
    let (svg, img) = outputs(&stem);
    for text in [
        "Figure 5A",
        "healthy",
        "cerebellar",
        "delay 40 ms",
        "early velocity difference (rad/s)",
        "dysmetria difference (deg)",
    ] {
        assert!(has_text(&svg, text), "SVG lacks the text {text:?}");
    }
    assert!(!has_text(&svg, "invalid"), "a NaN point was drawn");
    assert!(img.count(0..60, dark) > 300, "no title ink");
}

#[test]
fn empty_and_inconsistent_inputs_are_errors_naming_the_file() {
    let dir = out_dir("errors");
    let stem = dir.join("bad");
    let empty = line_figure(&stem, "t", &[], 2).unwrap_err();
    assert!(matches!(empty.kind, FigureErrorKind::Empty(_)));
    assert_eq!(empty.path, dir.join("bad.png"));
    let shown = empty.to_string();
    assert!(
        shown.contains("bad.png") && shown.contains("no panels"),
        "{shown}"
    );
    let _: &dyn std::error::Error = &empty;

    let no_series = Panel {
        title: "lonely".into(),
        ..Panel::default()
    };
    let e = line_figure(&stem, "t", &[no_series], 1).unwrap_err();
    assert!(matches!(e.kind, FigureErrorKind::Empty(_)), "{e}");
    assert!(e.to_string().contains("lonely"));

    let p = Panel {
        series: vec![series("s", |t| t, Style::default())],
        ..Panel::default()
    };
    let e = line_figure(&stem, "t", &[p], 0).unwrap_err();
    assert!(matches!(e.kind, FigureErrorKind::Invalid(_)), "{e}");

    let mismatched = Panel {
        series: vec![Series::new(
            "m",
            vec![1.0, 2.0],
            vec![1.0],
            Style::default(),
        )],
        ..Panel::default()
    };
    let e = line_figure(&stem, "t", &[mismatched], 1).unwrap_err();
    assert!(matches!(e.kind, FigureErrorKind::Invalid(_)), "{e}");
    assert!(e.to_string().contains("'m'"), "{e}");

    let e = bar_figure(&stem, "t", "y", &[]).unwrap_err();
    assert!(matches!(e.kind, FigureErrorKind::Empty(_)), "{e}");
    let e = scatter_figure(&stem, "t", "x", "y", &[]).unwrap_err();
    assert!(matches!(e.kind, FigureErrorKind::Empty(_)), "{e}");
    assert!(!dir.join("bad.png").exists() && !dir.join("bad.svg").exists());
}

#[test]
fn an_unwritable_path_is_an_error_not_a_panic() {
    let dir = out_dir("unwritable");
    let stem = dir.join("no such dir").join("fig");
    let bars = [Bar {
        group: "g".into(),
        label: "l".into(),
        value: 1.0,
    }];
    let e = bar_figure(&stem, "t", "y", &bars).unwrap_err();
    assert!(matches!(e.kind, FigureErrorKind::Draw(_)), "{e}");
    assert!(e.to_string().contains("no such dir"), "{e}");
}

fn white(p: [u8; 3]) -> bool {
    p == [255, 255, 255]
}

/// The long titles of Figures 5B and 7B on a one-panel (600 px) canvas stay inside it: no
/// ink in the outer 8 columns of the title band, and the layout's own width fits.
#[test]
fn titles_fit_inside_the_canvas() {
    let dir = out_dir("title");
    for (i, title) in [
        "Figure 5B: static perturbations, closed loop (50 ms)",
        "Figure 7B: torque pulses, closed loop (50 ms)",
        "Figure 9B: elbow flexor, flexion with a pulse against it, and a much longer tail",
    ]
    .iter()
    .enumerate()
    {
        let layout = title_layout(title, 600);
        assert!(
            layout.width() <= 600 - 32,
            "{title:?}: {layout:?} is {} px",
            layout.width()
        );
        assert_eq!(layout.lines.join(" "), *title, "wrapping lost words");
        let p = Panel {
            title: "elbow angle".into(),
            x_label: "t".into(),
            y_label: "y".into(),
            series: vec![series("s", |t| t, Style::solid(0))],
            ..Panel::default()
        };
        let stem = dir.join(format!("title{i}"));
        line_figure(&stem, title, &[p], 1).unwrap();
        let img = Image::load(&stem.with_extension("png"));
        assert_eq!(img.width, 600);
        let edge = |r: usize, c: usize| img.rgb[r * img.width + c];
        for r in 0..60 {
            for c in (0..8).chain(img.width - 8..img.width) {
                assert!(white(edge(r, c)), "{title:?}: ink at row {r}, column {c}");
            }
        }
        assert!(img.count(0..60, dark) > 300, "{title:?}: no title ink");
    }
    // A short title keeps one line at full size.
    assert_eq!(title_layout("Figure 6", 1200).lines.len(), 1);
    assert_eq!(title_layout("Figure 6", 1200).size, 30);
}

#[test]
fn no_two_series_of_a_panel_share_colour_and_dash() {
    // Figure 7B's old styles: both references dashed blue.
    let asked = [
        Style::dashed(0),
        Style::dashed(0),
        Style::solid(1),
        Style::solid(2),
        Style::solid(3),
        Style::solid(4),
    ];
    let got = distinct_styles(&asked);
    assert_eq!(got.len(), asked.len());
    assert_eq!(
        &got[..1],
        &asked[..1],
        "the first of a pair keeps its style"
    );
    assert_eq!(&got[2..], &asked[2..], "distinct styles are kept");
    for (i, a) in got.iter().enumerate() {
        for b in &got[i + 1..] {
            assert!(
                (a.colour % 10, a.dash) != (b.colour % 10, b.dash),
                "{got:?}"
            );
        }
    }
    // The duplicate takes a colour no other series of the panel has.
    assert_eq!(got[1].dash, Dash::Dashed);
    assert!(!asked.iter().any(|s| s.colour == got[1].colour), "{got:?}");
    // Palette indices wrap: 10 is colour 0 again.
    let wrapped = distinct_styles(&[Style::solid(0), Style::solid(10)]);
    assert_ne!(wrapped[0].colour % 10, wrapped[1].colour % 10);
    // Even 30 identical styles come out all different.
    let many = distinct_styles(&[Style::solid(0); 30]);
    for (i, a) in many.iter().enumerate() {
        for b in &many[i + 1..] {
            assert!((a.colour % 10, a.dash) != (b.colour % 10, b.dash));
        }
    }

    // In the PNG, two series asked for in the same dashed blue come out in two colours.
    let dir = out_dir("styles");
    let stem = dir.join("same");
    let p = Panel {
        title: "two references".into(),
        x_label: "t".into(),
        y_label: "y".into(),
        series: vec![
            series("reference (flexion)", |t| t, Style::dashed(0)),
            series("reference (extension)", |t| 2.0 - t, Style::dashed(0)),
        ],
        ..Panel::default()
    };
    line_figure(&stem, "styles", &[p], 1).unwrap();
    let img = Image::load(&stem.with_extension("png"));
    let palette: [[u8; 3]; 10] = [
        [31, 119, 180],
        [255, 127, 14],
        [44, 160, 44],
        [214, 39, 40],
        [148, 103, 189],
        [140, 86, 75],
        [227, 119, 194],
        [127, 127, 127],
        [188, 189, 34],
        [23, 190, 207],
    ];
    let shown: Vec<usize> = palette
        .iter()
        .map(|c| img.count(60..img.height, |p| p == *c))
        .collect();
    let colours = shown.iter().filter(|&&n| n > 200).count();
    assert_eq!(colours, 2, "series colours in the PNG: {shown:?}");
}

/// Figure 8A's curves (one per corner or crossing it) leave no free corner for a legend of
/// eight entries: the legend goes where no line passes, if need be above the data.
#[test]
fn legends_are_placed_off_the_data() {
    let t: Vec<f64> = (0..=1000).map(|i| i as f64 * 0.001).collect();
    let smooth =
        |a: f64, b: f64, t0: f64| move |t: f64| a + (b - a) / (1.0 + (-(t - t0) / 0.05).exp());
    let curve = |label: &str, f: &dyn Fn(f64) -> f64, style| {
        Series::new(label, t.clone(), t.iter().map(|&x| f(x)).collect(), style)
    };
    let fig8a = vec![
        curve(
            "reference (flexion)",
            &smooth(60.0, 90.0, 0.35),
            Style::dashed(0),
        ),
        curve(
            "reference (extension)",
            &smooth(90.0, 60.0, 0.35),
            Style::dashed(7),
        ),
        curve("flexion with", &smooth(60.0, 92.0, 0.3), Style::solid(1)),
        curve("flexion against", &smooth(60.0, 89.0, 0.4), Style::solid(2)),
        curve("extension with", &smooth(90.0, 56.0, 0.35), Style::solid(3)),
        curve(
            "extension against",
            &smooth(90.0, 61.0, 0.4),
            Style::solid(4),
        ),
    ];
    // One flat line through the middle and one along each edge: no corner is free.
    let crowded = vec![
        curve("top", &|_| 1.0, Style::solid(0)),
        curve("middle", &|_| 0.5, Style::solid(1)),
        curve("bottom", &|_| 0.0, Style::solid(2)),
    ];
    // Data only in the lower half: the legend fits above them without moving the axis.
    let low = vec![
        curve("low", &|x| 0.3 * x, Style::solid(0)),
        curve("ceiling", &|_| 1.0, Style::solid(1)),
    ];
    let plot = (492, 296);
    for (name, panel, widths) in [
        ("fig8a", fig8a, vec![130, 150, 80, 100, 100, 120, 100, 120]),
        ("crowded", crowded, vec![60, 60, 60]),
        ("low", low, vec![60, 60]),
    ] {
        let xr = -0.05..1.05;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for s in &panel {
            for &y in &s.y {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        let pad = (hi - lo) * 0.05;
        let yr = lo - pad..hi + pad;
        let p = place_legend(plot, &widths, &xr, &yr, &panel);
        assert!(p.x >= 0 && p.y >= 0, "{name}: {p:?}");
        assert!(p.x + p.width as i32 <= plot.0 as i32 && p.y + p.height as i32 <= plot.1 as i32);
        assert!(
            p.y_range.start <= yr.start && p.y_range.end >= yr.end,
            "{name}: {p:?}"
        );
        for s in &panel {
            for (&x, &y) in s.x.iter().zip(&s.y) {
                let (px, py) = plot_pixel(plot, &xr, &p.y_range, (x, y));
                assert!(
                    !p.covers(px, py, 1.0),
                    "{name}: {} at ({x}, {y}) is under the legend {p:?}",
                    s.label
                );
            }
        }
        if name == "low" {
            assert_eq!(p.y_range, yr, "a free corner needs no headroom");
        }
    }
}

/// Pulses are drawn as a shaded band with a legend entry.
#[test]
fn bands_are_shaded_with_a_legend_entry() {
    let dir = out_dir("bands");
    let stem = dir.join("pulse");
    let p = Panel {
        title: "pulse".into(),
        x_label: "t".into(),
        y_label: "y".into(),
        series: vec![series("s", |t| t, Style::solid(0))],
        bands: vec![Band {
            label: "pulse".into(),
            from: 0.5,
            to: 0.8,
            colour: 9,
        }],
    };
    line_figure(&stem, "bands", &[p], 1).unwrap();
    let (svg, img) = outputs(&stem);
    assert!(has_text(&svg, "pulse"));
    // Cyan at 20 % on white.
    let tint = |p: [u8; 3]| p[0] > 200 && p[0] < 225 && p[1] > 235 && p[2] > 240 && p[1] < 252;
    assert!(img.count(60..img.height, tint) > 3_000, "no band");
}

/// The heat map has a colour bar: right of the map, a column whose colour runs through
/// the whole scale, monotonically, from the top (highest) to the bottom (lowest).
#[test]
fn heat_maps_have_a_colour_bar() {
    let dir = out_dir("heatmap");
    let stem = dir.join("heat");
    let cols: Vec<String> = ["0.5", "1", "2"].iter().map(|s| s.to_string()).collect();
    let rows: Vec<String> = ["a", "b"].iter().map(|s| s.to_string()).collect();
    let values = vec![vec![0.1, 0.4, f64::NAN], vec![0.7, 0.9, 1.3]];
    heatmap_figure(
        &stem,
        &HeatMap {
            title: "Best score by a and b",
            x_label: "x",
            y_label: "y",
            columns: &cols,
            rows: &rows,
            values: &values,
        },
    )
    .unwrap();
    // (a small map: the SVG is shorter than `outputs` expects of a line figure)
    let svg = fs::read_to_string(stem.with_extension("svg")).unwrap();
    let img = Image::load(&stem.with_extension("png"));
    let (low, high) = ([68u8, 1, 84], [253u8, 231, 37]);
    let near = |p: [u8; 3], q: [u8; 3]| p.iter().zip(&q).all(|(a, b)| a.abs_diff(*b) <= 3);
    let bar = (img.width * 3 / 4..img.width).find(|&c| {
        let column: Vec<[u8; 3]> = (0..img.height)
            .map(|r| img.rgb[r * img.width + c])
            .collect();
        let Some(top) = column.iter().position(|&p| near(p, high)) else {
            return false;
        };
        let Some(bottom) = column.iter().rposition(|&p| near(p, low)) else {
            return false;
        };
        // Viridis' green channel rises with the value: it falls from top to bottom.
        bottom > top + 150 && column[top..=bottom].windows(2).all(|w| w[1][1] <= w[0][1])
    });
    assert!(
        bar.is_some(),
        "no column with a monotone viridis gradient right of the map"
    );
    assert!(has_text(&svg, "Best score"), "the colour bar has no label");
}

#[test]
fn the_stimulation_figure_marks_each_level_and_phase() {
    use arm26::control::Triphasic;
    use arm26::master::output::paper_figures::stimulation_panel;
    let p = Triphasic {
        u0: [0.15, 0.15, 0.107, 0.177, 0.136, 0.151],
        u_acc: 0.25,
        u_min: 0.005,
        t1: 0.2,
        t2: 0.7,
        u_dec: [0.15, 0.15, 0.083, 0.058, 0.079, 0.075],
        u_final: [0.15, 0.15, 0.168, 0.116, 0.158, 0.149],
        agonists: [false, false, true, false, true, false],
        involved: [false, false, true, true, true, true],
    };
    let panel = stimulation_panel("A  flexion", &p, 1.0);
    // the four elbow muscles, each a step line through its four levels
    assert_eq!(panel.series.len(), 4);
    let flexor = &panel.series[0];
    assert!(
        flexor.label == "Elbow_flexor (agonist) 0.107 | 0.250 | 0.083 | 0.168",
        "{}",
        flexor.label
    );
    assert_eq!(flexor.x, vec![0.0, 0.1, 0.1, 0.2, 0.2, 0.7, 0.7, 1.0]);
    assert_eq!(
        flexor.y,
        vec![0.107, 0.107, 0.25, 0.25, 0.083, 0.083, 0.168, 0.168]
    );
    assert!(panel.series[1]
        .label
        .contains("(antagonist) 0.177 | 0.005 |"));
    assert_eq!(panel.series[1].y[2], 0.005);
    // the phases are shaded
    assert_eq!(panel.bands.len(), 2);
    assert_eq!((panel.bands[0].from, panel.bands[0].to), (0.1, 0.2));
    assert_eq!((panel.bands[1].from, panel.bands[1].to), (0.2, 0.7));
    let styles: Vec<Style> = panel.series.iter().map(|s| s.style).collect();
    assert_eq!(distinct_styles(&styles), styles, "one look per muscle");
    let dir = out_dir("fig3");
    let stem = dir.join("fig3_stimulation");
    line_figure(&stem, "Figure 3", &[panel.clone(), panel], 1).unwrap();
    let (svg, png) = outputs(&stem);
    assert!(has_text(&svg, "Figure 3"));
    assert!(
        svg.contains("0.107 | 0.250 | 0.083 | 0.168"),
        "the levels are in the legend"
    );
    assert!(png.height > png.width / 2, "two panels stacked");
}
