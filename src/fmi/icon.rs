//! `model.png`, the icon of each `.fmu` (FMI 2.0 puts it at the root of the archive): a
//! drawing from a short list of shapes (each model's is in its folder of [`crate::fmus`]),
//! written as a PNG without any image library.

/// A shape on the 128 x 128 canvas, coordinates in pixels, x to the right, y down (forward
/// is up).
#[derive(Clone, Copy, Debug)]
pub enum Shape {
    /// A filled rectangle from `(x0, y0)` to `(x1, y1)`.
    Rect(f64, f64, f64, f64, Colour),
    /// A line from `(x0, y0)` to `(x1, y1)`, `width` pixels wide with round ends.
    Line(f64, f64, f64, f64, f64, Colour),
}

/// RGBA.
pub type Colour = [u8; 4];

pub const SIZE: usize = 128;
/// The palette the models' drawings share.
pub const STEEL: Colour = [60, 64, 72, 255];
pub const WHEEL: Colour = [30, 30, 34, 255];
pub const SPRING: Colour = [200, 120, 20, 255];
pub const FRAME: Colour = [40, 90, 160, 255];

fn covers(shape: &Shape, x: f64, y: f64) -> Option<Colour> {
    match *shape {
        Shape::Rect(x0, y0, x1, y1, c) => (x >= x0 && x <= x1 && y >= y0 && y <= y1).then_some(c),
        Shape::Line(x0, y0, x1, y1, width, c) => {
            let (dx, dy) = (x1 - x0, y1 - y0);
            let along = (((x - x0) * dx + (y - y0) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
            let (px, py) = (x0 + along * dx - x, y0 + along * dy - y);
            (px * px + py * py <= width * width / 4.0).then_some(c)
        }
    }
}

/// The RGBA pixels of `shapes`, later shapes over earlier ones, on a transparent ground.
pub fn pixels(shapes: &[Shape]) -> Vec<Colour> {
    let mut image = vec![[0, 0, 0, 0]; SIZE * SIZE];
    for (i, pixel) in image.iter_mut().enumerate() {
        let (x, y) = ((i % SIZE) as f64 + 0.5, (i / SIZE) as f64 + 0.5);
        for shape in shapes {
            if let Some(colour) = covers(shape, x, y) {
                *pixel = colour;
            }
        }
    }
    image
}

fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &byte in bytes {
        crc ^= u32::from(byte);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

fn adler32(bytes: &[u8]) -> u32 {
    let (mut a, mut b) = (1u32, 0u32);
    for &byte in bytes {
        a = (a + u32::from(byte)) % 65521;
        b = (b + a) % 65521;
    }
    (b << 16) | a
}

fn chunk(png: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    png.extend((data.len() as u32).to_be_bytes());
    let start = png.len();
    png.extend(kind);
    png.extend(data);
    let crc = crc32(&png[start..]);
    png.extend(crc.to_be_bytes());
}

/// The PNG file (RGBA, 8 bits) of `shapes`: zlib with stored (uncompressed) blocks, which
/// every decoder reads; some 65 kB.
pub fn png(shapes: &[Shape]) -> Vec<u8> {
    let mut raw = Vec::with_capacity(SIZE * (4 * SIZE + 1));
    for row in pixels(shapes).chunks(SIZE) {
        raw.push(0); // filter: none
        raw.extend(row.iter().flatten());
    }
    let mut zlib = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = raw.chunks(65_535).collect();
    for (k, block) in blocks.iter().enumerate() {
        zlib.push(u8::from(k + 1 == blocks.len()));
        let len = block.len() as u16;
        zlib.extend(len.to_le_bytes());
        zlib.extend((!len).to_le_bytes());
        zlib.extend(*block);
    }
    zlib.extend(adler32(&raw).to_be_bytes());
    let mut header = Vec::new();
    header.extend((SIZE as u32).to_be_bytes());
    header.extend((SIZE as u32).to_be_bytes());
    header.extend([8, 6, 0, 0, 0]); // 8 bits, RGBA, deflate, no filter choice, no interlace
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    chunk(&mut png, b"IHDR", &header);
    chunk(&mut png, b"IDAT", &zlib);
    chunk(&mut png, b"IEND", &[]);
    png
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The check values of the two checksums (the CRC of the PNG specification, the Adler-32
    /// of RFC 1950), on "123456789" and "Wikipedia".
    #[test]
    fn the_checksums_have_their_reference_values() {
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(adler32(b"Wikipedia"), 0x11E6_0398);
    }
}
