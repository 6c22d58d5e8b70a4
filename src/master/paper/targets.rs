//! Experimental targets of the paper's eq. 5: the means and (maximal) standard deviations
//! of the early-velocity and dysmetria differences of Bhanpuri et al. 2014, per static
//! perturbation. They are data, not code: the paper digitised them from a figure and they
//! are not available here, so they come from a CSV the user supplies, with its provenance.
//!
//! Format (header exactly as below, one row per case, all four cases once):
//! `case,dv0_mean,dv0_sd,dd_mean,dd_sd,provenance` with `case` one of `inertia_plus`,
//! `inertia_minus`, `damping_plus`, `damping_minus`; velocities in °/s, dysmetria in °; the
//! SDs are the larger of the (possibly asymmetric) bars, at least
//! [`MIN_SD_EARLY_VELOCITY`] and [`MIN_SD_DYSMETRIA`]. A field that holds a comma is
//! quoted; a row with more or fewer fields is refused, naming the row and the column.

use std::path::Path;

/// The four static cases, in report order.
pub const CASES: [&str; 4] = [
    "inertia_plus",
    "inertia_minus",
    "damping_plus",
    "damping_minus",
];

const HEADER: &str = "case,dv0_mean,dv0_sd,dd_mean,dd_sd,provenance";

/// Smallest accepted SD of an early-velocity difference [°/s]: a tenth of a degree per
/// second is below what a velocity digitised from a published figure resolves, and eq. 5
/// divides by the SD (a 1e-300 SD made a case infinite).
pub const MIN_SD_EARLY_VELOCITY: f64 = 0.1;

/// Smallest accepted SD of a dysmetria difference [°], for the same reason.
pub const MIN_SD_DYSMETRIA: f64 = 0.01;

/// Target of one case.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    /// Mean Δ early velocity [°/s].
    pub dv0_mean: f64,
    /// Maximal SD of Δ early velocity [°/s].
    pub dv0_sd: f64,
    /// Mean Δ dysmetria [°].
    pub dd_mean: f64,
    /// Maximal SD of Δ dysmetria [°].
    pub dd_sd: f64,
    /// Where the numbers come from.
    pub provenance: String,
}

impl Target {
    /// This case's term of eq. 5 for simulated differences Δv0 [°/s], Δd [°].
    pub fn cost(&self, dv0: f64, dd: f64) -> f64 {
        ((dv0 - self.dv0_mean) / self.dv0_sd).powi(2) + ((dd - self.dd_mean) / self.dd_sd).powi(2)
    }
}

/// Targets of the four cases, in [`CASES`] order.
#[derive(Debug, Clone, PartialEq)]
pub struct Targets(pub [Target; 4]);

impl Targets {
    /// Parses the CSV text (the `csv` crate: quoting as RFC 4180, a UTF-8 byte-order mark
    /// as Excel writes it accepted); `file` names the source in errors, which name the row
    /// and the column.
    pub fn parse(text: &str, file: &str) -> Result<Self, String> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut rdr = csv::ReaderBuilder::new()
            .has_headers(true)
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let cols: Vec<&str> = HEADER.split(',').collect();
        let header = rdr
            .headers()
            .map_err(|e| format!("{file} row 1: {e}"))?
            .clone();
        if header.is_empty() {
            return Err(format!("{file}: empty"));
        }
        if header.iter().ne(cols.iter().copied()) {
            let h: Vec<&str> = header.iter().collect();
            return Err(format!(
                "{file} row 1: header {:?}, expected {HEADER:?}",
                h.join(",")
            ));
        }
        let mut found: [Option<Target>; 4] = Default::default();
        for rec in rdr.records() {
            let rec = rec.map_err(|e| format!("{file}: {e}"))?;
            let row = rec.position().map_or(0, |p| p.line());
            if rec.iter().all(str::is_empty) {
                continue;
            }
            if rec.len() != cols.len() {
                let at = if rec.len() > cols.len() {
                    format!(
                        "column {} ({:?}) is one too many",
                        cols.len() + 1,
                        rec.get(cols.len()).unwrap_or("")
                    )
                } else {
                    format!("column {} ({}) is missing", rec.len() + 1, cols[rec.len()])
                };
                return Err(format!(
                    "{file} row {row}: {} fields, expected {} ({HEADER}): {at} (quote a field that holds a comma)",
                    rec.len(),
                    cols.len()
                ));
            }
            let f = |j: usize| rec.get(j).unwrap_or("");
            let k = CASES.iter().position(|c| *c == f(0)).ok_or_else(|| {
                format!(
                    "{file} row {row}, column case: {:?} is not one of {CASES:?}",
                    f(0)
                )
            })?;
            if found[k].is_some() {
                return Err(format!(
                    "{file} row {row}, column case: {:?} appears twice",
                    f(0)
                ));
            }
            let mut v = [0.0; 4];
            for (j, x) in v.iter_mut().enumerate() {
                let s = f(j + 1);
                *x = s
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| {
                        format!(
                            "{file} row {row}, column {}: {s:?} is not a finite number",
                            cols[j + 1]
                        )
                    })?;
                let floor = match j {
                    1 => Some((MIN_SD_EARLY_VELOCITY, "°/s")),
                    3 => Some((MIN_SD_DYSMETRIA, "°")),
                    _ => None,
                };
                if let Some((lo, unit)) = floor {
                    if *x < lo {
                        return Err(format!(
                            "{file} row {row}, column {}: {s} must be at least {lo} {unit} (the resolution of a digitised figure; eq. 5 divides by it)",
                            cols[j + 1]
                        ));
                    }
                }
            }
            if f(5).is_empty() {
                return Err(format!(
                    "{file} row {row}, column provenance: empty; say where the numbers come from"
                ));
            }
            found[k] = Some(Target {
                dv0_mean: v[0],
                dv0_sd: v[1],
                dd_mean: v[2],
                dd_sd: v[3],
                provenance: f(5).to_owned(),
            });
        }
        let missing: Vec<&str> = CASES
            .iter()
            .zip(&found)
            .filter(|(_, t)| t.is_none())
            .map(|(c, _)| *c)
            .collect();
        if !missing.is_empty() {
            return Err(format!("{file}: no row for {missing:?}"));
        }
        let [a, b, c, d] = found;
        match (a, b, c, d) {
            (Some(a), Some(b), Some(c), Some(d)) => Ok(Self([a, b, c, d])),
            _ => Err(format!("{file}: incomplete")),
        }
    }

    /// Reads a targets file (at most 1 MiB).
    pub fn load(path: &Path) -> Result<Self, String> {
        let text = crate::master::files::read_capped(path, 1 << 20)?;
        Self::parse(&text, &path.display().to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = "case,dv0_mean,dv0_sd,dd_mean,dd_sd,provenance\n\
        inertia_plus,-10,5,2,1,made up for a test\n\
        inertia_minus,8,4,-1,1,\"made up, with a comma\"\n\
        damping_plus,-12,6,-1.5,1,x\n\
        damping_minus,12,6,1.5,1,x\n";

    #[test]
    fn parses_and_evaluates_eq5() {
        let t = Targets::parse(GOOD, "t.csv").expect("parse");
        assert_eq!(t.0[1].provenance, "made up, with a comma");
        // on the mean: 0; one SD off in each: 2
        assert_eq!(t.0[0].cost(-10.0, 2.0), 0.0);
        assert_eq!(t.0[0].cost(-5.0, 3.0), 2.0);
    }

    #[test]
    fn errors_name_row_and_column() {
        let bad = |from: &str, to: &str| {
            Targets::parse(&GOOD.replacen(from, to, 1), "t.csv").expect_err("must fail")
        };
        assert!(bad("inertia_plus,-10,5", "inertia_plus,-10,-5")
            .contains("row 2, column dv0_sd: -5 must be at least 0.1"));
        assert!(
            bad("damping_plus,-12", "damping_plus,abc").contains("row 4, column dv0_mean: \"abc\"")
        );
        assert!(bad("damping_minus", "damping_mimus").contains("row 5, column case"));
        assert!(bad("case,dv0_mean", "case,dv_mean").contains("row 1: header"));
        assert!(bad("damping_minus,12,6,1.5,1,x\n", "").contains("no row for [\"damping_minus\"]"));
        assert!(bad("damping_minus", "damping_plus").contains("appears twice"));
        assert!(bad(",x\n", ",\n").contains("column provenance"));
        assert!(bad(
            "damping_plus,-12,6,-1.5,1,x",
            "damping_plus,-12,6,-1.5,1e-300,x"
        )
        .contains("row 4, column dd_sd: 1e-300 must be at least 0.01"));
        // an unquoted comma, a 7th column, a trailing comma: refused with row and column
        for extra in ["x,y", "x,"] {
            let e = bad(
                "damping_plus,-12,6,-1.5,1,x",
                &format!("damping_plus,-12,6,-1.5,1,{extra}"),
            );
            assert!(
                e.contains("row 4: 7 fields") && e.contains("column 7"),
                "{e}"
            );
        }
    }

    #[test]
    fn a_byte_order_mark_as_excel_writes_it_is_accepted() {
        let t = Targets::parse(&format!("\u{feff}{GOOD}"), "t.csv").expect("BOM");
        assert_eq!(t, Targets::parse(GOOD, "t.csv").expect("plain"));
    }
}
