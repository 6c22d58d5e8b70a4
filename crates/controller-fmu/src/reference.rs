//! The spindle reference λ(t), λ̇(t): the CSV file named by the `reference` parameter,
//! inside the FMU's `resources/` folder, read in fmi2ExitInitializationMode.
//!
//! Format: comma-separated, a header `time,<m>.l_CE × 6,<m>.v_CE × 6` (muscles in
//! [`MUSCLE_NAMES`] order; a name may be in double quotes, blanks around a field and `\r`
//! line ends are ignored), then one row per communication grid point from t = 0, in SI
//! units (s, m, m/s). Blank lines are skipped. Every number must be finite, the first
//! time 0 and the times increasing; at the first fmi2DoStep each row's time is checked
//! against k h. The file may have at most [`MAX_BYTES`] bytes.

use arm26_model::model::{MUSCLE_NAMES, N_MUSCLES};
use std::io::Read;
use std::path::{Component, Path, PathBuf};

/// Largest reference file accepted, in bytes (64 MiB).
pub const MAX_BYTES: u64 = 64 << 20;

/// Tolerance of the grid [s, relative to max(1, |t|)]: times and step sizes closer than
/// this are equal (masters pass step sizes that jitter in the last bits).
pub const GRID_TOL: f64 = 1e-9;

/// Columns of a row: time, six l_CE, six v_CE.
pub const COLUMNS: usize = 1 + 2 * N_MUSCLES;

/// Whether `a` and `b` are the same grid time (or step size).
pub fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= GRID_TOL * a.abs().max(b.abs()).max(1.0)
}

/// λ and λ̇ on the grid.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Reference {
    /// Time of row k [s].
    pub time: Vec<f64>,
    /// λ at row k [m].
    pub lambda: Vec<[f64; N_MUSCLES]>,
    /// λ̇ at row k [m/s].
    pub lambda_dot: Vec<[f64; N_MUSCLES]>,
}

/// The header's column names.
pub fn header() -> Vec<String> {
    let mut h = vec!["time".to_owned()];
    for f in ["l_CE", "v_CE"] {
        h.extend(MUSCLE_NAMES.iter().map(|m| format!("{m}.{f}")));
    }
    h
}

impl Reference {
    /// The number of rows.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// A reference from rows (time, λ, λ̇), checked as a file is.
    pub fn from_rows(
        rows: impl IntoIterator<Item = (f64, [f64; N_MUSCLES], [f64; N_MUSCLES])>,
    ) -> Result<Self, String> {
        let mut r = Reference::default();
        for (t, l, v) in rows {
            r.time.push(t);
            r.lambda.push(l);
            r.lambda_dot.push(v);
        }
        r.validate()?;
        Ok(r)
    }

    /// Rows present, every number finite, the first time 0, the times increasing.
    pub fn validate(&self) -> Result<(), String> {
        if self.is_empty() {
            return Err("no data rows after the header".into());
        }
        if self.lambda.len() != self.len() || self.lambda_dot.len() != self.len() {
            return Err("time, lambda and dlambda have different lengths".into());
        }
        for (k, t) in self.time.iter().enumerate() {
            let finite = t.is_finite()
                && self.lambda[k].iter().all(|x| x.is_finite())
                && self.lambda_dot[k].iter().all(|x| x.is_finite());
            if !finite {
                return Err(format!("row {k}: a number is not finite"));
            }
            if k == 0 && !same_time(*t, 0.0) {
                return Err(format!("row 0: the first row must be at t = 0, not {t} s"));
            }
            if k > 0 && *t <= self.time[k - 1] {
                return Err(format!(
                    "row {k}: time {t} s is not after the previous row's {} s",
                    self.time[k - 1]
                ));
            }
        }
        Ok(())
    }

    /// Every row k at time k h (within [`GRID_TOL`]).
    pub fn check_grid(&self, h: f64) -> Result<(), String> {
        for (k, t) in self.time.iter().enumerate() {
            let want = k as f64 * h;
            if !same_time(*t, want) {
                return Err(format!(
                    "row {k} (data row {}) is at t = {t} s, but grid point {k} of the communication step {h} s is at {want} s: the reference must hold one row per grid point from t = 0",
                    k + 1
                ));
            }
        }
        Ok(())
    }
}

/// Parses the text of a reference file. Errors name the line (1-based, the header is
/// line 1) and the column (1-based, with its name).
pub fn parse(text: &str) -> Result<Reference, String> {
    let want = header();
    let mut lines = text
        .strip_prefix('\u{feff}')
        .unwrap_or(text)
        .split('\n')
        .enumerate();
    let head = lines.next().map(|(_, l)| l).unwrap_or_default();
    let fields: Vec<&str> = head.split(',').map(unquote).collect();
    if fields.len() != COLUMNS {
        return Err(format!(
            "line 1 (header): {} columns, expected {COLUMNS}: {}",
            fields.len(),
            want.join(",")
        ));
    }
    for (c, (got, name)) in fields.iter().zip(&want).enumerate() {
        if got != name {
            return Err(format!(
                "line 1 (header), column {}: \"{got}\", expected \"{name}\" (header {})",
                c + 1,
                want.join(",")
            ));
        }
    }
    let mut r = Reference::default();
    for (n, line) in lines {
        let line_no = n + 1;
        if line.trim().is_empty() {
            continue;
        }
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != COLUMNS {
            return Err(format!(
                "line {line_no}: {} columns, expected {COLUMNS}",
                cells.len()
            ));
        }
        let mut row = [0.0; COLUMNS];
        for (c, cell) in cells.iter().enumerate() {
            let cell = cell.trim();
            let where_ = || format!("line {line_no}, column {} ({})", c + 1, want[c]);
            let x: f64 = cell
                .parse()
                .map_err(|_| format!("{}: \"{cell}\" is not a number", where_()))?;
            if !x.is_finite() {
                return Err(format!("{}: {cell} is not finite", where_()));
            }
            row[c] = x;
        }
        let t = row[0];
        if r.time.is_empty() && !same_time(t, 0.0) {
            return Err(format!(
                "line {line_no}, column 1 (time): the first row must be at t = 0, not {t} s"
            ));
        }
        if let Some(&prev) = r.time.last() {
            if t <= prev {
                return Err(format!(
                    "line {line_no}, column 1 (time): {t} s is not after the previous row's {prev} s"
                ));
            }
        }
        r.time.push(t);
        r.lambda.push(core::array::from_fn(|i| row[1 + i]));
        r.lambda_dot
            .push(core::array::from_fn(|i| row[1 + N_MUSCLES + i]));
    }
    r.validate()?;
    Ok(r)
}

/// A header field without blanks, `\r` and one pair of double quotes.
fn unquote(s: &str) -> &str {
    let s = s.trim();
    s.strip_prefix('"')
        .and_then(|x| x.strip_suffix('"'))
        .unwrap_or(s)
}

/// Reads and parses the reference file at `path` (at most [`MAX_BYTES`]).
pub fn load(path: &Path) -> Result<Reference, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("cannot open it: {e}"))?;
    let size = file.metadata().map(|m| m.len()).unwrap_or(0);
    if size > MAX_BYTES {
        return Err(format!(
            "{size} bytes, more than the limit of {MAX_BYTES} bytes (64 MiB)"
        ));
    }
    let mut bytes = Vec::new();
    file.take(MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read it: {e}"))?;
    if bytes.len() as u64 > MAX_BYTES {
        return Err(format!("more than the limit of {MAX_BYTES} bytes (64 MiB)"));
    }
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        format!(
            "not UTF-8 text (byte {}): a CSV of numbers is expected",
            e.valid_up_to()
        )
    })?;
    parse(text)
}

/// A valid value of the `reference` parameter: a relative path inside `resources/` (no
/// root, no `..`), not empty.
pub fn check_name(name: &str) -> Result<(), String> {
    let p = Path::new(name);
    let inside = !name.is_empty()
        && p.components()
            .all(|c| matches!(c, Component::Normal(_) | Component::CurDir))
        && p.components().any(|c| matches!(c, Component::Normal(_)));
    if inside {
        Ok(())
    } else {
        Err(format!(
            "reference = \"{name}\" must name a file inside the FMU's resources folder (a relative path without ..)"
        ))
    }
}

/// The folder of a `file:` resource URI (`file:///a/b`, `file://localhost/a/b`,
/// `file:/a/b`; percent-escapes decoded).
pub fn resources_dir(uri: Option<&str>) -> Result<PathBuf, String> {
    let uri = uri.ok_or("fmuResourceLocation was NULL at fmi2Instantiate")?;
    let path = if let Some(rest) = uri.strip_prefix("file://") {
        let rest = rest.strip_prefix("localhost").unwrap_or(rest);
        rest.starts_with('/').then_some(rest)
    } else {
        uri.strip_prefix("file:").filter(|r| r.starts_with('/'))
    };
    let path = path.ok_or_else(|| {
        format!("fmuResourceLocation \"{uri}\" is not a local file URI (file:///...)")
    })?;
    let mut bytes = Vec::with_capacity(path.len());
    let raw = path.as_bytes();
    let mut k = 0;
    while k < raw.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match (raw[k], raw.get(k + 1).copied(), raw.get(k + 2).copied()) {
            (b'%', Some(a), Some(b)) if hex(a).is_some() && hex(b).is_some() => {
                bytes.push((hex(a).unwrap_or(0) * 16 + hex(b).unwrap_or(0)) as u8);
                k += 3;
            }
            (c, _, _) => {
                bytes.push(c);
                k += 1;
            }
        }
    }
    String::from_utf8(bytes)
        .map(|p| PathBuf::from(drive_path(p, cfg!(windows))))
        .map_err(|_| format!("fmuResourceLocation \"{uri}\" does not decode to UTF-8"))
}

/// The path of a file URI's path part on Windows (`windows`): `/C:/a/b` (of
/// `file:///C:/a/b`, as importers there write it) is `C:/a/b`, not a folder `C:` under the
/// current drive's root; elsewhere, and without a drive letter, `path` unchanged.
fn drive_path(path: String, windows: bool) -> String {
    let b = path.as_bytes();
    if windows && b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':' {
        path[1..].to_owned()
    } else {
        path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(rows: usize) -> String {
        let mut s = header().join(",") + "\n";
        for k in 0..rows {
            let t = k as f64 * 1e-3;
            let mut cells = vec![t.to_string()];
            cells.extend((0..N_MUSCLES).map(|i| (0.1 + 1e-3 * i as f64 + t).to_string()));
            cells.extend((0..N_MUSCLES).map(|i| (-0.01 * i as f64).to_string()));
            s += &(cells.join(",") + "\n");
        }
        s
    }

    #[test]
    fn a_good_file_is_read_to_the_bit() {
        let r = parse(&file(5)).expect("parse");
        assert_eq!(r.len(), 5);
        assert_eq!(r.time[3], 3.0 * 1e-3);
        assert_eq!(r.lambda[2][4], 0.1 + 1e-3 * 4.0 + 2.0 * 1e-3);
        assert_eq!(r.lambda_dot[1][5], -0.01 * 5.0);
        r.check_grid(1e-3).expect("on the 1 ms grid");
        assert!(r.check_grid(2e-3).unwrap_err().contains("row 1"));
        // quotes, blanks, CRLF, a BOM and a trailing blank line are accepted
        let quoted = file(2)
            .replacen("time,", "\u{feff}\"time\" , ", 1)
            .replace('\n', "\r\n")
            + "\r\n";
        assert_eq!(
            parse(&quoted).expect("quoted"),
            parse(&file(2)).expect("plain")
        );
    }

    /// `text` with the cell at `line` (1-based), `column` (1-based) replaced; `None`
    /// removes the cell.
    fn edit(text: &str, line: usize, column: usize, cell: Option<&str>) -> String {
        let mut lines: Vec<String> = text.split('\n').map(str::to_owned).collect();
        let mut cells: Vec<&str> = lines[line - 1].split(',').collect();
        match cell {
            Some(c) => cells[column - 1] = c,
            None => {
                cells.remove(column - 1);
            }
        }
        lines[line - 1] = cells.join(",");
        lines.join("\n")
    }

    #[test]
    fn a_bad_number_is_named_by_line_and_column() {
        let e = parse(&edit(&file(4), 4, 2, Some("abc"))).unwrap_err();
        assert!(
            e.contains("line 4, column 2 (Shoulder_Anteversion.l_CE)"),
            "{e}"
        );
        assert!(e.contains("\"abc\" is not a number"), "{e}");
        let e = parse(&edit(&file(4), 3, 13, Some("inf"))).unwrap_err();
        assert!(
            e.contains("line 3, column 13 (biart_extensor.v_CE)") && e.contains("not finite"),
            "{e}"
        );
        let e = parse(&edit(&file(4), 5, 8, Some("NaN"))).unwrap_err();
        assert!(
            e.contains("line 5, column 8") && e.contains("not finite"),
            "{e}"
        );
        let off = parse(&edit(&file(3), 3, 1, Some("0.0005"))).expect("off-grid times parse");
        assert!(off.check_grid(1e-3).unwrap_err().contains("row 1"));
        let e = parse(&edit(&file(3), 2, 1, Some("0.5"))).unwrap_err();
        assert!(
            e.contains("line 2, column 1 (time)") && e.contains("t = 0"),
            "{e}"
        );
        let e = parse(&edit(&file(3), 4, 1, Some("0.001"))).unwrap_err();
        assert!(e.contains("line 4") && e.contains("not after"), "{e}");
    }

    #[test]
    fn a_wrong_header_is_named() {
        let e = parse(&edit(&file(2), 1, 4, Some("Elbow_flexor.lCE"))).unwrap_err();
        assert!(
            e.contains("line 1 (header), column 4") && e.contains("\"Elbow_flexor.l_CE\""),
            "{e}"
        );
        let e = parse(&edit(&file(2), 1, 1, None)).unwrap_err();
        assert!(e.contains("12 columns, expected 13"), "{e}");
        assert!(parse("").unwrap_err().contains("line 1"));
        assert!(parse(&file(0)).unwrap_err().contains("no data rows"));
    }

    #[test]
    fn short_rows_are_refused() {
        let e = parse(&edit(&file(3), 2, 13, None)).unwrap_err();
        assert!(e.contains("line 2: 12 columns, expected 13"), "{e}");
        let e = parse(&(file(2) + "0.002,1\n")).unwrap_err();
        assert!(e.contains("line 4: 2 columns"), "{e}");
    }

    #[test]
    fn an_oversized_or_missing_file_is_refused() {
        let dir = std::env::temp_dir().join(format!("controller-ref-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let big = dir.join("big.csv");
        let f = std::fs::File::create(&big).expect("create");
        f.set_len(MAX_BYTES + 1).expect("sparse file");
        let e = load(&big).unwrap_err();
        assert!(e.contains("more than the limit"), "{e}");
        let good = dir.join("good.csv");
        std::fs::write(&good, file(3)).expect("write");
        assert_eq!(load(&good).expect("load").len(), 3);
        assert!(load(&dir.join("missing.csv"))
            .unwrap_err()
            .contains("cannot open"));
        std::fs::write(&good, [0xff, 0xfe, b'a']).expect("write");
        assert!(load(&good).unwrap_err().contains("UTF-8"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn names_stay_inside_resources() {
        for ok in ["reference.csv", "runs/flexion.csv", "./a.csv"] {
            assert!(check_name(ok).is_ok(), "{ok}");
        }
        for bad in ["", "/etc/passwd", "../x.csv", "a/../../x.csv", ".", "./"] {
            assert!(check_name(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn resource_uris_become_folders() {
        let p = |u: &str| resources_dir(Some(u)).map(|p| p.display().to_string());
        assert_eq!(
            p("file:///tmp/fmu/resources"),
            Ok("/tmp/fmu/resources".into())
        );
        assert_eq!(
            p("file:///tmp/a%20b/resources/"),
            Ok("/tmp/a b/resources/".into())
        );
        assert_eq!(p("file://localhost/x"), Ok("/x".into()));
        assert_eq!(p("file:/x/%zz"), Ok("/x/%zz".into()));
        assert!(p("http://example.org/r").is_err());
        assert!(p("file://host/r").is_err());
        assert!(resources_dir(None).unwrap_err().contains("NULL"));
        // a drive letter on Windows (the URI file:///C:/a/b%20c)
        assert_eq!(drive_path("/C:/a/b c".into(), true), "C:/a/b c");
        assert_eq!(drive_path("/C:/a".into(), false), "/C:/a");
        assert_eq!(drive_path("/a/b".into(), true), "/a/b");
        assert_eq!(drive_path("/".into(), true), "/");
    }
}
