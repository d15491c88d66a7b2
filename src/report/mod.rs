//! Headless outputs over the same simulation: the text and JSON summary of an
//! experiment, its curve as CSV, Figure 7 as SVG, and a sweep table.
pub mod compare;
pub mod csv;
pub mod summary;
pub mod svg;
pub mod sweep;
