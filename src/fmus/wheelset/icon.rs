//! The wheelset's `model.png`.

use crate::fmi::icon::{Shape, FRAME, SPRING, STEEL, WHEEL};

/// The wheelset seen from above: two wheels on their axle, joined by a spring and a damper
/// on each side to the frame rails (blue).
pub const SHAPES: &[Shape] = &[
    Shape::Line(10.0, 8.0, 10.0, 120.0, 6.0, FRAME),
    Shape::Line(118.0, 8.0, 118.0, 120.0, 6.0, FRAME),
    Shape::Line(30.0, 64.0, 98.0, 64.0, 8.0, STEEL),
    Shape::Rect(22.0, 36.0, 34.0, 92.0, WHEEL),
    Shape::Rect(94.0, 36.0, 106.0, 92.0, WHEEL),
    Shape::Line(13.0, 50.0, 22.0, 50.0, 4.0, SPRING),
    Shape::Line(13.0, 78.0, 22.0, 78.0, 4.0, SPRING),
    Shape::Line(106.0, 50.0, 115.0, 50.0, 4.0, SPRING),
    Shape::Line(106.0, 78.0, 115.0, 78.0, 4.0, SPRING),
];
