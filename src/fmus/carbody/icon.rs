//! The carbody's `model.png`.

use crate::fmi::icon::{Shape, FRAME, SPRING, STEEL};

/// The carbody seen from above (forward is up): its long body (grey), the two bogie frames
/// under it at +L and -L (blue), and the secondary springs at +/-b2 on each (orange).
pub const SHAPES: &[Shape] = &[
    Shape::Rect(40.0, 6.0, 88.0, 122.0, STEEL),
    Shape::Line(30.0, 26.0, 98.0, 26.0, 8.0, FRAME),
    Shape::Line(30.0, 102.0, 98.0, 102.0, 8.0, FRAME),
    Shape::Line(46.0, 18.0, 46.0, 34.0, 5.0, SPRING),
    Shape::Line(82.0, 18.0, 82.0, 34.0, 5.0, SPRING),
    Shape::Line(46.0, 94.0, 46.0, 110.0, 5.0, SPRING),
    Shape::Line(82.0, 94.0, 82.0, 110.0, 5.0, SPRING),
];
