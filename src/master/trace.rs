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
}

impl Trace {
    /// An empty trace with these columns.
    pub fn new(name: &str, names: Vec<String>) -> Self {
        let values = vec![Vec::new(); names.len()];
        Self {
            name: name.into(),
            time: Vec::new(),
            names,
            values,
        }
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

    /// CSV with a `time` column first, full precision.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("time");
        for n in &self.names {
            s.push(',');
            s.push_str(n);
        }
        s.push('\n');
        for k in 0..self.time.len() {
            let _ = write!(s, "{}", self.time[k]);
            for c in &self.values {
                let _ = write!(s, ",{}", c[k]);
            }
            s.push('\n');
        }
        s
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
        assert_eq!(t.to_csv(), "time,a,b\n0,0,1\n1,2,3\n");
    }
}
