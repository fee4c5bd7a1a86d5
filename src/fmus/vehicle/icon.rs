//! The vehicle's `model.png`.

use crate::fmi::icon::{Shape, FRAME, STEEL, WHEEL};

/// The vehicle seen from above (forward is up): the carbody (grey), under it the two bogie
/// frames (blue), each with its two wheelsets (black).
pub const SHAPES: &[Shape] = &[
    Shape::Rect(34.0, 4.0, 94.0, 124.0, STEEL),
    Shape::Rect(26.0, 12.0, 32.0, 22.0, WHEEL),
    Shape::Rect(96.0, 12.0, 102.0, 22.0, WHEEL),
    Shape::Rect(26.0, 34.0, 32.0, 44.0, WHEEL),
    Shape::Rect(96.0, 34.0, 102.0, 44.0, WHEEL),
    Shape::Rect(26.0, 84.0, 32.0, 94.0, WHEEL),
    Shape::Rect(96.0, 84.0, 102.0, 94.0, WHEEL),
    Shape::Rect(26.0, 106.0, 32.0, 116.0, WHEEL),
    Shape::Rect(96.0, 106.0, 102.0, 116.0, WHEEL),
    Shape::Line(29.0, 28.0, 99.0, 28.0, 6.0, FRAME),
    Shape::Line(29.0, 100.0, 99.0, 100.0, 6.0, FRAME),
];
