//! A recorded co-simulation run: every output at every communication point, by name.

use std::fmt::Write as _;

/// Time series of named columns sampled at the communication points.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trace {
    /// Experiment name.
    pub name: String,
    /// Communication points [s].
    pub time: Vec<f64>,
    /// Column names (FMU variable names, plus the master's own, e.g. `u_open.<muscle>`).
    pub names: Vec<String>,
    /// `values[c][k]`: column c at time k.
    pub values: Vec<Vec<f64>>,
    /// Unit of each column (as the FMU declares it, "1" for the master's stimulations;
    /// empty: none).
    pub units: Vec<String>,
}

impl Trace {
    /// An empty trace with these columns.
    pub fn new(name: &str, names: Vec<String>) -> Self {
        let values = vec![Vec::new(); names.len()];
        let units = vec![String::new(); names.len()];
        Self {
            name: name.into(),
            time: Vec::new(),
            names,
            values,
            units,
        }
    }

    /// The same trace with these column units (one per column).
    pub fn with_units(mut self, units: Vec<String>) -> Self {
        self.units = units;
        self.units.resize(self.names.len(), String::new());
        self
    }

    /// Appends one row (one value per column).
    pub fn push(&mut self, t: f64, row: &[f64]) {
        self.time.push(t);
        for (c, v) in self.values.iter_mut().zip(row) {
            c.push(*v);
        }
    }

    /// The column of that name.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|k| self.values[k].as_slice())
    }

    /// Linear interpolation of a column at time `t` (clamped to the ends).
    pub fn at(&self, name: &str, t: f64) -> Option<f64> {
        let c = self.column(name)?;
        let n = self.time.len();
        if n == 0 {
            return None;
        }
        let k = self.time.partition_point(|&x| x <= t);
        if k == 0 {
            return Some(c[0]);
        }
        if k >= n {
            return Some(c[n - 1]);
        }
        let (t0, t1) = (self.time[k - 1], self.time[k]);
        let w = if t1 > t0 { (t - t0) / (t1 - t0) } else { 1.0 };
        Some(c[k - 1] + w * (c[k] - c[k - 1]))
    }

    /// CSV with a `time` column first. Headers carry the unit in brackets
    /// (`elbow.angle [rad]`): one header row, so pandas, R, Excel and gnuplot read the file
    /// as they read any CSV, and the unit stays with its column. Values in SI, each in the
    /// shortest text that reads back to the same number ([`csv_number`]).
    pub fn to_csv(&self) -> String {
        let mut s = String::from("time [s]");
        for (n, u) in self.names.iter().zip(&self.units) {
            s.push(',');
            s.push_str(n);
            if !u.is_empty() {
                let _ = write!(s, " [{u}]");
            }
        }
        s.push('\n');
        for k in 0..self.time.len() {
            s.push_str(&csv_number(self.time[k]));
            for c in &self.values {
                s.push(',');
                s.push_str(&csv_number(c[k]));
            }
            s.push('\n');
        }
        s
    }
}

impl Trace {
    /// Reads what [`Trace::to_csv`] wrote (a `time` column first, headers `name [unit]` or
    /// `name`, one number per cell). Errors name the line and the column.
    pub fn from_csv(name: &str, text: &str) -> Result<Self, String> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines.next().ok_or("an empty file: no header line")?;
        let split = |h: &str| -> (String, String) {
            let h = h.trim();
            match h.strip_suffix(']').and_then(|x| x.rsplit_once(" [")) {
                Some((n, u)) => (n.to_owned(), u.to_owned()),
                None => (h.to_owned(), String::new()),
            }
        };
        let mut heads = header.split(',').map(split);
        match heads.next() {
            Some((t, _)) if t == "time" => {}
            other => {
                return Err(format!(
                    "line 1: the first column must be `time`, not {:?}",
                    other.map(|x| x.0).unwrap_or_default()
                ))
            }
        }
        let (names, units): (Vec<String>, Vec<String>) = heads.unzip();
        let mut trace = Trace::new(name, names).with_units(units);
        let width = trace.names.len();
        let mut row = vec![0.0; width];
        for (k, line) in lines {
            let mut cells = line.split(',');
            let mut number = |c: usize| -> Result<f64, String> {
                let cell = cells
                    .next()
                    .ok_or_else(|| format!("line {}: {} columns expected", k + 1, width + 1))?;
                cell.trim().parse::<f64>().map_err(|_| {
                    format!("line {}, column {}: {cell:?} is not a number", k + 1, c + 1)
                })
            };
            let t = number(0)?;
            for (c, v) in row.iter_mut().enumerate() {
                *v = number(c + 1)?;
            }
            if cells.next().is_some() {
                return Err(format!("line {}: more than {} columns", k + 1, width + 1));
            }
            if trace.time.last().is_some_and(|last| !(t > *last)) {
                return Err(format!("line {}: time {t} does not increase", k + 1));
            }
            trace.push(t, &row);
        }
        Ok(trace)
    }
}

/// The shortest text that parses back to `v` exactly: plain decimals for magnitudes in
/// [1e-4, 1e15), scientific notation otherwise (so 1e-30 is not thirty digits); zero of
/// either sign is `0`.
pub fn csv_number(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if !v.is_finite() || (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::Trace;

    #[test]
    fn interpolates_and_writes_csv() {
        let mut t = Trace::new("x", vec!["a".into(), "b".into()]);
        t.push(0.0, &[0.0, 1.0]);
        t.push(1.0, &[2.0, 3.0]);
        assert_eq!(t.at("a", 0.25), Some(0.5));
        assert_eq!(t.at("b", 5.0), Some(3.0));
        assert_eq!(t.at("c", 0.0), None);
        assert_eq!(t.to_csv(), "time [s],a,b\n0,0,1\n1,2,3\n");
        let t = t.with_units(vec!["rad".into(), String::new()]);
        assert!(t.to_csv().starts_with("time [s],a [rad],b\n"));
        // and back, exactly
        assert_eq!(Trace::from_csv("x", &t.to_csv()), Ok(t.clone()));
        for (bad, why) in [
            ("", "empty"),
            ("t,a\n0,1\n", "first column must be `time`"),
            ("time,a\n0,x\n", "line 2, column 2: \"x\" is not a number"),
            ("time,a\n0\n", "line 2: 2 columns expected"),
            ("time,a\n0,1,2\n", "line 2: more than 2 columns"),
            ("time,a\n0,1\n0,2\n", "line 3: time 0 does not increase"),
        ] {
            let e = Trace::from_csv("x", bad).unwrap_err();
            assert!(e.contains(why), "{bad:?}: {e}");
        }
    }

    #[test]
    fn numbers_are_the_shortest_that_read_back() {
        use super::csv_number;
        for v in [
            0.1,
            1.0 / 3.0,
            1e-30,
            -2.5e-300,
            123456.789,
            1e20,
            f64::MIN_POSITIVE,
        ] {
            let s = csv_number(v);
            assert_eq!(s.parse::<f64>(), Ok(v), "{s}");
            assert!(s.len() <= 24, "{s}");
        }
        assert_eq!(csv_number(-0.0), "0");
        assert_eq!(csv_number(1e-30), "1e-30");
        assert_eq!(csv_number(0.25), "0.25");
    }
}
