//! What the master writes: the plotting layer and heat maps, the paper's figures, the run
//! CSVs, summary and page (`index.html`) of `reproduce`, and the reports of `calibrate` and
//! `explore`.

pub mod animation;
pub mod calibration_report;
pub mod explore_report;
pub mod figures;
pub mod glyphs;
pub mod heatmap;
pub mod paper_figures;
pub mod report_html;
pub mod summary;
