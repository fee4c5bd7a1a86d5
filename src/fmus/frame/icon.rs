//! The bogie frame's `model.png`, which the monolithic bogie shares.

use crate::fmi::icon::{Shape, FRAME, STEEL, WHEEL};

/// The bogie frame seen from above: side frames and a cross beam (blue), the two wheelsets
/// under it at +a and -a.
pub const SHAPES: &[Shape] = &[
    Shape::Line(32.0, 28.0, 96.0, 28.0, 6.0, STEEL),
    Shape::Line(32.0, 100.0, 96.0, 100.0, 6.0, STEEL),
    Shape::Rect(24.0, 14.0, 34.0, 42.0, WHEEL),
    Shape::Rect(94.0, 14.0, 104.0, 42.0, WHEEL),
    Shape::Rect(24.0, 86.0, 34.0, 114.0, WHEEL),
    Shape::Rect(94.0, 86.0, 104.0, 114.0, WHEEL),
    Shape::Line(16.0, 8.0, 16.0, 120.0, 8.0, FRAME),
    Shape::Line(112.0, 8.0, 112.0, 120.0, 8.0, FRAME),
    Shape::Line(16.0, 64.0, 112.0, 64.0, 10.0, FRAME),
];
