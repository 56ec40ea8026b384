//! Helpers shared by the DDS round-trip tests: a test card image, writer
//! options, RGBA8 decoding, bcdec on the stored blocks, error measures and
//! hand-built files from the dds crate's header writer.

// Each test file is its own crate and uses a different subset of these.
#![allow(dead_code)]

use texel_core::RgbaImage;
use texel_core::dds::{BcFormat, DdsFile, DecodedPixels, EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind};

/// A test card like a photo's texture: gradients, a soft ring and an alpha ramp.
pub fn pattern(width: u32, height: u32, seed: u32) -> RgbaImage {
    let mut image = RgbaImage::new(width, height).expect("small");
    for y in 0..height {
        for x in 0..width {
            let fx = x as f32 / width.max(2) as f32;
            let fy = y as f32 / height.max(2) as f32;
            let ring = (((fx - 0.5).powi(2) + (fy - 0.5).powi(2)).sqrt() * 5.0 + seed as f32).sin() * 0.5 + 0.5;
            let r = (fx * 255.0) as u8;
            let g = (fy * 255.0) as u8;
            let b = (ring * 255.0) as u8;
            let a = (255.0 - fx * 128.0) as u8;
            image.put(x, y, [r, g, b, a]);
        }
    }
    image
}

pub fn options(format: EncodeFormat, header: HeaderKind, srgb: bool) -> EncodeOptions {
    EncodeOptions { format, srgb, mips: true, header, cube: false, quality: EncodeQuality::Fast }
}

pub fn rgba8(file: &DdsFile, layer: u32, face: u32, mip: u32) -> (Vec<u8>, bool) {
    match file.decode(layer, face, mip, 0).expect("decodes").pixels {
        DecodedPixels::Rgba8 { srgb, pixels } => (pixels, srgb),
        DecodedPixels::RgbaF32 { .. } => panic!("expected RGBA8"),
    }
}

/// bcdec run directly on the stored blocks, clipped to the surface.
pub fn bcdec_reference(file: &DdsFile, layer: u32, face: u32, mip: u32) -> Vec<u8> {
    let bytes = file.surface_bytes(layer, face, mip).expect("surface");
    let (width, height, _) = file.mip_size(mip);
    let bc = file.bc_format().expect("BC");
    let block_bytes = bc.bytes_per_block() as usize;
    let blocks_x = width.div_ceil(4) as usize;
    let mut out = vec![0u8; (width * height * 4) as usize];
    for (index, block) in bytes.chunks_exact(block_bytes).enumerate() {
        let mut rgba = [0u8; 64];
        match bc {
            BcFormat::Bc1 => bcdec_rs::bc1(block, &mut rgba, 16),
            BcFormat::Bc3 => bcdec_rs::bc3(block, &mut rgba, 16),
            BcFormat::Bc7 => bcdec_rs::bc7(block, &mut rgba, 16),
            BcFormat::Bc5Unorm => {
                let mut rg = [0u8; 32];
                bcdec_rs::bc5(block, &mut rg, 8, false);
                for t in 0..16 {
                    rgba[t * 4..t * 4 + 4].copy_from_slice(&[rg[t * 2], rg[t * 2 + 1], 0, 255]);
                }
            }
            other => panic!("the writer does not write {other:?}"),
        }
        let (bx, by) = ((index % blocks_x) as u32 * 4, (index / blocks_x) as u32 * 4);
        for y in 0..4 {
            for x in 0..4 {
                if bx + x < width && by + y < height {
                    let dst = (((by + y) * width + bx + x) * 4) as usize;
                    let src = ((y * 4 + x) * 4) as usize;
                    out[dst..dst + 4].copy_from_slice(&rgba[src..src + 4]);
                }
            }
        }
    }
    out
}

pub fn errors(decoded: &[u8], source: &[u8], channels: &[usize]) -> (u8, f32) {
    let mut worst = 0u8;
    let mut sum = 0u64;
    let mut count = 0u64;
    for (d, s) in decoded.chunks_exact(4).zip(source.chunks_exact(4)) {
        for &c in channels {
            let diff = d[c].abs_diff(s[c]);
            worst = worst.max(diff);
            sum += u64::from(diff);
            count += 1;
        }
    }
    (worst, sum as f32 / count.max(1) as f32)
}

/// A file made of `header` followed by `data`.
pub fn with_header(header: &dds::header::Header, data: &[u8]) -> Vec<u8> {
    let mut bytes = Vec::new();
    header.write(&mut bytes).expect("header");
    bytes.extend_from_slice(data);
    bytes
}
