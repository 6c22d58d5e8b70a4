//! Shared helpers of the integration tests: the authors' 2019 data shipped in
//! `tests/data/arm26-2019/` (copied from `shared/data/arm26-2019`, MIT licence, see its
//! README) and a minimal CSV reader for it.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::PathBuf;

/// Path of a file in `tests/data/`.
pub fn data_path(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(rel)
}

/// One CSV row by column name.
pub struct Row(pub HashMap<String, String>);

impl Row {
    pub fn f(&self, col: &str) -> f64 {
        let v = self
            .0
            .get(col)
            .unwrap_or_else(|| panic!("column {col} missing"));
        v.parse()
            .unwrap_or_else(|e| panic!("column {col} = {v:?}: {e}"))
    }
    pub fn s(&self, col: &str) -> &str {
        self.0
            .get(col)
            .map(String::as_str)
            .unwrap_or_else(|| panic!("column {col} missing"))
    }
}

/// Reads a comma-separated file without quoting (the shipped data has none).
pub fn read_csv(rel: &str) -> Vec<Row> {
    let path = data_path(rel);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap_or_default()
        .split(',')
        .map(str::to_owned)
        .collect();
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            Row(header
                .iter()
                .cloned()
                .zip(l.split(',').map(str::to_owned))
                .collect())
        })
        .collect()
}

/// Index of a muscle by the group's name.
pub fn muscle_index(name: &str) -> usize {
    arm26::model::MUSCLE_NAMES
        .iter()
        .position(|m| *m == name)
        .unwrap_or_else(|| panic!("unknown muscle {name}"))
}

/// |a − b| ≤ tol · max(|b|, scale).
#[track_caller]
pub fn assert_close(what: &str, got: f64, want: f64, tol: f64, scale: f64) {
    let bound = tol * want.abs().max(scale);
    assert!(
        (got - want).abs() <= bound,
        "{what}: got {got:e}, want {want:e} (|diff| {:e} > {bound:e})",
        (got - want).abs()
    );
}
