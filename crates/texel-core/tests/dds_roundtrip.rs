//! Writer -> reader round trips for every format the writer supports, plus
//! reader checks on hand-built layouts the writer does not make (volumes,
//! luminance, trailing data).
//!
//! Uncompressed formats must come back exactly. BC formats are lossy: the
//! decode must equal `bcdec_rs` run directly on the stored blocks (so the
//! reader assembles blocks and clips edges right), and must stay within the
//! documented error of the source (see `BC_TOLERANCES`).

use texel_core::RgbaImage;
use texel_core::dds::{
    BcFormat, DdsError, DdsFile, DdsLimits, DecodedPixels, DxgiFormat, EncodeFormat, EncodeOptions, EncodeQuality,
    HeaderKind, TextureKind, encode_dds, write_dds,
};
use texel_core::image::srgb;
use texel_core::mip::{ColorSpace, MipChain};

/// A test card like a photo's texture: gradients, a soft ring and an alpha ramp.
fn pattern(width: u32, height: u32, seed: u32) -> RgbaImage {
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

/// Per BC format: (largest error of any channel value, largest mean error),
/// in 1/255 steps, for level 0 of the 64 x 64 `pattern` (RGB for BC1, RGBA
/// for BC3 / BC7 at `EncodeQuality::Fast`, RG for BC5). Measured with
/// block_compression 0.11: BC1 12 / 2.6, BC3 12 / 2.0, BC5 1 / 0.5, BC7
/// 8 / 1.7; the bounds leave some room. Small images and small mips pack a
/// whole gradient into one block, where any BC encoder errs far more, so
/// they are only checked against bcdec on their blocks.
const BC_TOLERANCES: [(EncodeFormat, u8, f32); 4] = [
    (EncodeFormat::Bc1, 16, 3.5),
    (EncodeFormat::Bc3, 16, 3.0),
    (EncodeFormat::Bc5, 2, 1.0),
    (EncodeFormat::Bc7, 12, 2.5),
];

fn options(format: EncodeFormat, header: HeaderKind, srgb: bool) -> EncodeOptions {
    EncodeOptions { format, srgb, mips: true, header, cube: false, quality: EncodeQuality::Fast }
}

fn rgba8(file: &DdsFile, layer: u32, face: u32, mip: u32) -> (Vec<u8>, bool) {
    match file.decode(layer, face, mip, 0).expect("decodes").pixels {
        DecodedPixels::Rgba8 { srgb, pixels } => (pixels, srgb),
        DecodedPixels::RgbaF32 { .. } => panic!("expected RGBA8"),
    }
}

/// bcdec run directly on the stored blocks, clipped to the surface.
fn bcdec_reference(file: &DdsFile, layer: u32, face: u32, mip: u32) -> Vec<u8> {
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

/// The channels a format keeps: BC1 drops alpha, BC5 keeps red and green.
fn kept_channels(format: EncodeFormat) -> &'static [usize] {
    match format {
        EncodeFormat::Bc1 => &[0, 1, 2],
        EncodeFormat::Bc5 => &[0, 1],
        _ => &[0, 1, 2, 3],
    }
}

fn errors(decoded: &[u8], source: &[u8], channels: &[usize]) -> (u8, f32) {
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

fn expected_dxgi(format: EncodeFormat, srgb: bool) -> DxgiFormat {
    match (format, srgb) {
        (EncodeFormat::Rgba8, false) => DxgiFormat::R8G8B8A8_UNORM,
        (EncodeFormat::Rgba8, true) => DxgiFormat::R8G8B8A8_UNORM_SRGB,
        (EncodeFormat::Bgra8, false) => DxgiFormat::B8G8R8A8_UNORM,
        (EncodeFormat::Bgra8, true) => DxgiFormat::B8G8R8A8_UNORM_SRGB,
        (EncodeFormat::Bc1, false) => DxgiFormat::BC1_UNORM,
        (EncodeFormat::Bc1, true) => DxgiFormat::BC1_UNORM_SRGB,
        (EncodeFormat::Bc3, false) => DxgiFormat::BC3_UNORM,
        (EncodeFormat::Bc3, true) => DxgiFormat::BC3_UNORM_SRGB,
        (EncodeFormat::Bc5, _) => DxgiFormat::BC5_UNORM,
        (EncodeFormat::Bc7, false) => DxgiFormat::BC7_UNORM,
        (EncodeFormat::Bc7, true) => DxgiFormat::BC7_UNORM_SRGB,
    }
}

#[test]
fn every_format_and_header_round_trips_with_mips() {
    // 37 x 21: not a multiple of 4, not a power of two; 8 x 8 and 1 x 1 for the small end.
    for (width, height) in [(64, 64), (37, 21), (8, 8), (1, 1)] {
        let source = pattern(width, height, 3);
        for format in EncodeFormat::ALL {
            for header in [HeaderKind::Legacy, HeaderKind::Dx10] {
                for srgb in [false, true] {
                    if (format == EncodeFormat::Bc5 && srgb)
                        || (format == EncodeFormat::Bc7 && header == HeaderKind::Legacy)
                    {
                        continue; // refused, see `invalid_requests_are_refused`
                    }
                    let what = format!("{format:?} {header:?} srgb={srgb} {width}x{height}");
                    let options = options(format, header, srgb);
                    let bytes = encode_dds(std::slice::from_ref(&source), &options).expect(&what);
                    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect(&what);
                    let chain =
                        MipChain::generate(source.clone(), if srgb { ColorSpace::Srgb } else { ColorSpace::Linear })
                            .expect("chain");
                    assert_eq!((file.width(), file.height(), file.depth()), (width, height, 1), "{what}");
                    assert_eq!(file.mip_levels() as usize, chain.levels.len(), "{what}");
                    assert_eq!(file.header_kind(), header, "{what}");
                    let recorded_srgb = srgb && header == HeaderKind::Dx10;
                    assert_eq!(file.is_srgb(), recorded_srgb, "{what}");
                    assert_eq!(file.dxgi_format(), expected_dxgi(format, recorded_srgb), "{what}");
                    assert_eq!(file.bc_format().is_some(), format.is_block_compressed(), "{what}");
                    let info = file.info();
                    assert_eq!(info.trailing_bytes, 0, "{what}");
                    assert_eq!(
                        info.total_bytes as usize + if header == HeaderKind::Dx10 { 148 } else { 128 },
                        bytes.len()
                    );
                    for (mip, level) in chain.levels.iter().enumerate() {
                        let mip = mip as u32;
                        let (decoded, decoded_srgb) = rgba8(&file, 0, 0, mip);
                        assert_eq!(decoded_srgb, recorded_srgb, "{what}");
                        if !format.is_block_compressed() {
                            assert_eq!(decoded, level.pixels, "{what} level {mip}: uncompressed must be exact");
                            continue;
                        }
                        assert_eq!(
                            decoded,
                            bcdec_reference(&file, 0, 0, mip),
                            "{what} level {mip}: decode != bcdec on the blocks"
                        );
                        if (width, height, mip) != (64, 64, 0) {
                            continue;
                        }
                        let (worst, mean) = errors(&decoded, &level.pixels, kept_channels(format));
                        let (_, max_worst, max_mean) =
                            BC_TOLERANCES.iter().find(|(f, _, _)| *f == format).copied().expect("tolerance");
                        assert!(
                            worst <= max_worst && mean <= max_mean,
                            "{what} level {mip}: error worst {worst} mean {mean:.2}, allowed {max_worst} / {max_mean}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn bc1_keeps_opaque_solid_blocks_opaque() {
    // Solid blocks give equal endpoints, which is BC1's three-colour mode:
    // index 3 there is transparent black, so the writer must use index 0.
    let mut image = RgbaImage::new(8, 8).expect("small");
    for y in 0..8 {
        for x in 0..8 {
            image.put(x, y, if x < 4 { [200, 100, 50, 255] } else { [0, 0, 0, 255] });
        }
    }
    let bytes = encode_dds(std::slice::from_ref(&image), &options(EncodeFormat::Bc1, HeaderKind::Legacy, false))
        .expect("encodes");
    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses");
    let (decoded, _) = rgba8(&file, 0, 0, 0);
    assert!(decoded.chunks_exact(4).all(|p| p[3] == 255), "every texel stays opaque");
    assert!(errors(&decoded, &image.pixels, &[0, 1, 2]).0 <= 4, "565 rounding only");
}

#[test]
fn arrays_cubes_and_cube_arrays_round_trip() {
    let layers: Vec<RgbaImage> = (0..3).map(|seed| pattern(16, 8, seed)).collect();
    let bytes = encode_dds(&layers, &options(EncodeFormat::Bc7, HeaderKind::Dx10, true)).expect("array");
    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("array parses");
    assert_eq!((file.array_size(), file.faces(), file.kind(), file.mip_levels()), (3, 1, TextureKind::Texture2d, 5));
    for layer in 0..3 {
        for mip in 0..5 {
            assert_eq!(rgba8(&file, layer, 0, mip).0, bcdec_reference(&file, layer, 0, mip));
        }
        let (decoded, _) = rgba8(&file, layer, 0, 0);
        let means: Vec<f32> = layers.iter().map(|source| errors(&decoded, &source.pixels, &[0, 1, 2, 3]).1).collect();
        let closest = (0..3).min_by(|&a, &b| means[a].total_cmp(&means[b])).expect("three layers");
        assert_eq!(closest, layer as usize, "layer {layer} decodes to its own image (mean errors {means:?})");
    }
    assert!(matches!(file.decode(3, 0, 0, 0), Err(DdsError::OutOfRange { what: "array layer", .. })));

    let faces: Vec<RgbaImage> = (0..6).map(|seed| pattern(8, 8, seed * 7)).collect();
    for (header, format) in [
        (HeaderKind::Legacy, EncodeFormat::Bc1),
        (HeaderKind::Legacy, EncodeFormat::Bgra8),
        (HeaderKind::Dx10, EncodeFormat::Bc3),
    ] {
        let options = EncodeOptions { cube: true, ..options(format, header, false) };
        let bytes = encode_dds(&faces, &options).expect("cube");
        let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("cube parses");
        assert!(file.is_cube(), "{header:?} {format:?}");
        assert_eq!((file.array_size(), file.faces(), file.mip_levels()), (1, 6, 4));
        assert_eq!(file.info().dimension, "cube");
        for face in 0..6 {
            let (decoded, _) = rgba8(&file, 0, face, 0);
            if format == EncodeFormat::Bgra8 {
                assert_eq!(decoded, faces[face as usize].pixels, "face {face}");
            } else {
                assert_eq!(decoded, bcdec_reference(&file, 0, face, 0));
            }
        }
    }

    let twelve: Vec<RgbaImage> = (0..12).map(|seed| pattern(4, 4, seed)).collect();
    let options = EncodeOptions { cube: true, ..options(EncodeFormat::Rgba8, HeaderKind::Dx10, false) };
    let file =
        DdsFile::parse(&encode_dds(&twelve, &options).expect("cube array"), &DdsLimits::default()).expect("parses");
    assert_eq!((file.array_size(), file.faces(), file.kind()), (2, 6, TextureKind::Cube));
    for cube in 0..2 {
        for face in 0..6 {
            assert_eq!(
                rgba8(&file, cube, face, 1).0,
                MipChain::generate(twelve[(cube * 6 + face) as usize].clone(), ColorSpace::Linear)
                    .expect("chain")
                    .levels[1]
                    .pixels
            );
        }
    }
}

#[test]
fn write_dds_takes_given_levels() {
    let base = pattern(6, 3, 1);
    let chain = MipChain::generate(base, ColorSpace::Linear).expect("chain").levels;
    let bytes =
        write_dds(&[chain[..2].to_vec()], &options(EncodeFormat::Rgba8, HeaderKind::Dx10, false)).expect("two levels");
    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses");
    assert_eq!(file.mip_levels(), 2);
    assert_eq!(file.info().bytes_per_level, vec![6 * 3 * 4, 3 * 4]);
    assert_eq!(rgba8(&file, 0, 0, 1).0, chain[1].pixels);
}

#[test]
fn invalid_requests_are_refused() {
    let image = pattern(8, 8, 0);
    let refuse = |images: &[RgbaImage], options: EncodeOptions| match encode_dds(images, &options) {
        Err(DdsError::Encode { reason }) => reason,
        other => panic!("expected an Encode error, got {other:?}"),
    };
    assert!(
        refuse(std::slice::from_ref(&image), options(EncodeFormat::Bc7, HeaderKind::Legacy, false)).contains("DX10")
    );
    assert!(refuse(std::slice::from_ref(&image), options(EncodeFormat::Bc5, HeaderKind::Dx10, true)).contains("sRGB"));
    assert!(
        refuse(&[image.clone(), image.clone()], options(EncodeFormat::Rgba8, HeaderKind::Legacy, false))
            .contains("arrays")
    );
    let cube = EncodeOptions { cube: true, ..options(EncodeFormat::Bc1, HeaderKind::Dx10, false) };
    assert!(refuse(&vec![image.clone(); 5], cube).contains("six"));
    assert!(refuse(&vec![pattern(8, 4, 0); 6], cube).contains("square"));
    assert!(refuse(&[], cube).contains("no image"));
    let empty = RgbaImage { width: 0, height: 0, pixels: Vec::new() };
    assert!(refuse(&[empty], options(EncodeFormat::Rgba8, HeaderKind::Dx10, false)).contains("no texels"));
    let broken = RgbaImage { width: 4, height: 4, pixels: vec![0; 10] };
    assert!(refuse(&[broken], options(EncodeFormat::Rgba8, HeaderKind::Dx10, false)).contains("bytes"));
    let wrong_level = vec![vec![pattern(8, 8, 0), pattern(3, 4, 0)]];
    assert!(matches!(
        write_dds(&wrong_level, &options(EncodeFormat::Rgba8, HeaderKind::Dx10, false)),
        Err(DdsError::Encode { .. })
    ));
}

#[test]
fn srgb_files_become_linear_sampler_textures() {
    let image = pattern(8, 4, 2);
    let bytes = encode_dds(std::slice::from_ref(&image), &options(EncodeFormat::Rgba8, HeaderKind::Dx10, true))
        .expect("encodes");
    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses");
    let texture = file.to_texture2d(0, 0).expect("texture");
    assert_eq!(texture.levels.len(), 4);
    let texel = texture.levels[0].texels[5];
    let source = image.get(5, 0);
    assert_eq!(texel[0], srgb::byte_to_linear(source[0]));
    assert_eq!(texel[3], f32::from(source[3]) / 255.0);

    let bytes = encode_dds(std::slice::from_ref(&image), &options(EncodeFormat::Rgba8, HeaderKind::Dx10, false))
        .expect("encodes");
    let texture = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses").to_texture2d(0, 0).expect("texture");
    assert_eq!(texture.levels[0].texels[5][0], f32::from(source[0]) / 255.0);
}

#[test]
fn info_has_the_fields_the_cli_prints() {
    let bytes =
        encode_dds(&[pattern(256, 256, 0)], &options(EncodeFormat::Bc1, HeaderKind::Legacy, false)).expect("encodes");
    let info = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses").info();
    assert_eq!((info.width, info.height, info.depth, info.mip_levels, info.array_size), (256, 256, 1, 9, 1));
    assert_eq!(info.format, "BC1_UNORM");
    assert_eq!(info.legacy_fourcc.as_deref(), Some("DXT1"));
    assert_eq!(info.header, "legacy");
    assert_eq!(info.bytes_per_level[0], 256 * 256 / 2);
    assert_eq!(*info.bytes_per_level.last().expect("levels"), 8);
    assert!((info.compression_ratio - 8.0).abs() < 0.01, "BC1 is 8:1 against RGBA8, got {}", info.compression_ratio);
    assert!(info.is_block_compressed && !info.is_cube && !info.is_volume && !info.is_float && !info.is_srgb);
    let json: serde_json::Value = serde_json::to_value(&info).expect("serializes");
    for key in
        ["width", "height", "depth", "mip_levels", "array_size", "format", "is_cube", "is_volume", "bytes_per_level"]
    {
        assert!(json.get(key).is_some(), "JSON has {key}");
    }
}

// ---------------------------------------------------------------------------
// Reader-only layouts, built with the dds crate's header writer.
// ---------------------------------------------------------------------------

fn with_header(header: &dds::header::Header, data: &[u8]) -> Vec<u8> {
    let mut bytes = Vec::new();
    header.write(&mut bytes).expect("header");
    bytes.extend_from_slice(data);
    bytes
}

#[test]
fn volumes_store_level_by_level_with_halving_depth() {
    use dds::header::{Dx10Header, DxgiFormat as D, Header};
    // 4 x 2 x 3, R8G8B8A8, 2 levels: level 0 has 3 slices of 4 x 2, level 1 one slice of 2 x 1.
    let mut header = Dx10Header::new_volume(4, 2, 3, D::R8G8B8A8_UNORM);
    header.mipmap_count = std::num::NonZeroU32::new(2).expect("2");
    let level0: Vec<u8> = (0..3 * 4 * 2 * 4).map(|i| i as u8).collect();
    let level1: Vec<u8> = (0..2 * 4).map(|i| 200 + i as u8).collect();
    let bytes = with_header(&Header::Dx10(header.clone()), &[level0.clone(), level1.clone()].concat());
    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("volume");
    assert!(file.is_volume());
    assert_eq!((file.width(), file.height(), file.depth(), file.mip_levels()), (4, 2, 3, 2));
    assert_eq!(file.mip_size(1), (2, 1, 1));
    assert_eq!(file.info().bytes_per_level, vec![96, 8]);
    assert_eq!(file.surface_bytes(0, 0, 0).expect("level 0"), &level0[..]);
    for slice in 0..3 {
        assert_eq!(rgba8_slice(&file, 0, slice), level0[slice as usize * 32..slice as usize * 32 + 32]);
    }
    assert_eq!(rgba8_slice(&file, 1, 0), level1);
    assert!(matches!(file.decode(0, 0, 1, 1), Err(DdsError::OutOfRange { what: "depth slice", .. })));
    assert!(file.to_texture2d(0, 0).is_err(), "a volume has no 2D mip chain");

    // The same volume in a legacy header.
    let legacy = Header::Dx10(header).to_dx9().expect("legacy volume");
    let file =
        DdsFile::parse(&with_header(&Header::Dx9(legacy), &[level0.clone(), level1].concat()), &DdsLimits::default())
            .expect("legacy volume");
    assert!(file.is_volume());
    assert_eq!(rgba8_slice(&file, 0, 2), level0[64..96]);

    // Truncated inside level 0 of the volume.
    let file = DdsFile::parse(&bytes[..148 + 50], &DdsLimits::default());
    assert_eq!(
        file.map(|_| ()).map_err(|e| e.to_string()),
        Err("R8G8B8A8_UNORM data is truncated: level 0 needs 96 bytes, the file has 50 left".to_owned())
    );
}

fn rgba8_slice(file: &DdsFile, mip: u32, slice: u32) -> Vec<u8> {
    match file.decode(0, 0, mip, slice).expect("slice").pixels {
        DecodedPixels::Rgba8 { pixels, .. } => pixels,
        DecodedPixels::RgbaF32 { .. } => panic!("RGBA8"),
    }
}

#[test]
fn trailing_bytes_are_accepted_and_reported() {
    let mut bytes =
        encode_dds(&[pattern(5, 5, 0)], &options(EncodeFormat::Bc3, HeaderKind::Legacy, false)).expect("encodes");
    let exact = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses");
    bytes.extend_from_slice(&[0xAB; 1000]);
    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("trailing data is fine");
    assert_eq!(file.info().trailing_bytes, 1000);
    assert_eq!(file.decode(0, 0, 0, 0).expect("decodes"), exact.decode(0, 0, 0, 0).expect("decodes"));
    let owned = DdsFile::parse_owned(bytes, &DdsLimits::default()).expect("owned");
    assert_eq!(owned.surface_bytes(0, 0, 2).expect("level 2"), exact.surface_bytes(0, 0, 2).expect("level 2"));
}

#[test]
fn luminance_and_alpha_formats_map_channels_as_documented() {
    use dds::header::{Dx9Header, Dx9PixelFormat, Header, MaskPixelFormat, PixelFormatFlags, RgbBitCount};
    let mask = |flags, bits, r, a| {
        Dx9PixelFormat::Mask(MaskPixelFormat {
            flags,
            rgb_bit_count: bits,
            r_bit_mask: r,
            g_bit_mask: 0,
            b_bit_mask: 0,
            a_bit_mask: a,
        })
    };
    let decode = |pf: Dx9PixelFormat, data: &[u8]| {
        let file =
            DdsFile::parse(&with_header(&Header::Dx9(Dx9Header::new_image(2, 1, pf)), data), &DdsLimits::default())
                .expect("parses");
        (file.format_name().to_owned(), file.dxgi_format(), rgba8(&file, 0, 0, 0).0)
    };
    let (name, dxgi, pixels) = decode(mask(PixelFormatFlags::LUMINANCE, RgbBitCount::Count8, 0xFF, 0), &[10, 250]);
    assert_eq!(
        (name.as_str(), dxgi, pixels),
        ("L8 (legacy)", DxgiFormat::UNKNOWN, vec![10, 10, 10, 255, 250, 250, 250, 255])
    );
    let (name, _, pixels) =
        decode(mask(PixelFormatFlags::LUMINANCE_ALPHA, RgbBitCount::Count16, 0xFF, 0xFF00), &[10, 20, 30, 40]);
    assert_eq!((name.as_str(), pixels), ("A8L8 (legacy)", vec![10, 10, 10, 20, 30, 30, 30, 40]));
    let (name, dxgi, pixels) = decode(mask(PixelFormatFlags::ALPHA, RgbBitCount::Count8, 0, 0xFF), &[7, 9]);
    assert_eq!((name.as_str(), dxgi, pixels), ("A8_UNORM", DxgiFormat::A8_UNORM, vec![0, 0, 0, 7, 0, 0, 0, 9]));
    // X1R5G5B5 is not in the dds crate's table: decoded by our mask decoder.
    let x1r5g5b5 = Dx9PixelFormat::Mask(MaskPixelFormat {
        flags: PixelFormatFlags::RGB,
        rgb_bit_count: RgbBitCount::Count16,
        r_bit_mask: 0x7C00,
        g_bit_mask: 0x3E0,
        b_bit_mask: 0x1F,
        a_bit_mask: 0,
    });
    let (name, _, pixels) = decode(x1r5g5b5, &[0x1F, 0x7C, 0xE0, 0x03]);
    assert_eq!((name.as_str(), pixels), ("X1R5G5B5 (legacy)", vec![255, 0, 255, 255, 0, 255, 0, 255]));
}

#[test]
fn r_and_rg_formats_read_like_d3d() {
    use dds::header::{Dx10Header, DxgiFormat as D, Header};
    let decode = |format, data: &[u8]| {
        let bytes = with_header(&Header::Dx10(Dx10Header::new_image(1, 1, format)), data);
        rgba8(&DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses"), 0, 0, 0).0
    };
    assert_eq!(decode(D::R8_UNORM, &[77]), vec![77, 0, 0, 255]);
    assert_eq!(decode(D::R8G8_UNORM, &[77, 88]), vec![77, 88, 0, 255]);
    assert_eq!(decode(D::A8_UNORM, &[66]), vec![0, 0, 0, 66]);
    assert_eq!(decode(D::R8_SNORM, &[0]), vec![128, 128, 128, 255], "signed zero shows as mid grey");
    assert_eq!(decode(D::B8G8R8X8_UNORM, &[1, 2, 3, 4]), vec![3, 2, 1, 255]);
}

#[test]
fn float_formats_decode_to_f32() {
    use dds::header::{Dx10Header, DxgiFormat as D, Header};
    let bytes = with_header(
        &Header::Dx10(Dx10Header::new_image(1, 1, D::R32G32B32A32_FLOAT)),
        &[2.5f32, -1.0, 0.25, 1.0].iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>(),
    );
    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses");
    assert!(file.is_float());
    let image = file.decode(0, 0, 0, 0).expect("decodes");
    assert_eq!(image.pixels, DecodedPixels::RgbaF32 { pixels: vec![2.5, -1.0, 0.25, 1.0] });
    assert_eq!(image.to_rgba_image(0.0).expect("preview").pixels, vec![255, 0, 137, 255]);
    let bytes = with_header(&Header::Dx10(Dx10Header::new_image(1, 1, D::R32_FLOAT)), &3.0f32.to_le_bytes());
    let image = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses").decode(0, 0, 0, 0).expect("decodes");
    assert_eq!(image.pixels, DecodedPixels::RgbaF32 { pixels: vec![3.0, 0.0, 0.0, 1.0] });
}

// ---------------------------------------------------------------------------
// Fuzz seeds: `TEXEL_FUZZ_SEEDS=fuzz/corpus/dds_read cargo test -p texel-core
// --test dds_roundtrip write_fuzz_seeds -- --ignored` (from the workspace
// root) rewrites the small valid files the fuzzer starts from.
// ---------------------------------------------------------------------------

#[test]
#[ignore = "writes the fuzz seed corpus; run on purpose"]
fn write_fuzz_seeds() {
    use dds::header::{
        Dx9Header, Dx9PixelFormat, Dx10Header, DxgiFormat as D, FourCC, Header, MaskPixelFormat, PixelFormatFlags,
        RgbBitCount,
    };
    let Some(dir) = std::env::var_os("TEXEL_FUZZ_SEEDS") else {
        println!("set TEXEL_FUZZ_SEEDS to the seed folder");
        return;
    };
    let dir = std::path::PathBuf::from(dir);
    std::fs::create_dir_all(&dir).expect("seed folder");
    let mut seeds: Vec<(String, Vec<u8>)> = Vec::new();

    // Everything the writer makes, small, with mips.
    let image = pattern(6, 5, 1);
    for format in EncodeFormat::ALL {
        for header in [HeaderKind::Legacy, HeaderKind::Dx10] {
            for srgb in [false, true] {
                if let Ok(bytes) = encode_dds(std::slice::from_ref(&image), &options(format, header, srgb)) {
                    seeds.push((
                        format!(
                            "writer-{}-{}-{}.dds",
                            format.cli_name(),
                            header.name(),
                            if srgb { "srgb" } else { "unorm" }
                        ),
                        bytes,
                    ));
                }
            }
        }
    }
    let faces: Vec<RgbaImage> = (0..6).map(|seed| pattern(4, 4, seed)).collect();
    let cube = |format, header| EncodeOptions { cube: true, ..options(format, header, false) };
    seeds.push((
        "writer-cube-bc1-legacy.dds".into(),
        encode_dds(&faces, &cube(EncodeFormat::Bc1, HeaderKind::Legacy)).expect("cube"),
    ));
    let twelve: Vec<RgbaImage> = (0..12).map(|seed| pattern(2, 2, seed)).collect();
    seeds.push((
        "writer-cube-array-rgba8.dds".into(),
        encode_dds(&twelve, &cube(EncodeFormat::Rgba8, HeaderKind::Dx10)).expect("cubes"),
    ));
    let layers: Vec<RgbaImage> = (0..3).map(|seed| pattern(8, 8, seed)).collect();
    seeds.push((
        "writer-array-bc7.dds".into(),
        encode_dds(&layers, &options(EncodeFormat::Bc7, HeaderKind::Dx10, true)).expect("array"),
    ));

    // Hand-made headers for what the writer does not make.
    let bytes_of = |header: Header, data_len: usize| {
        let mut bytes = with_header(&header, &[]);
        bytes.extend((0..data_len).map(|i| (i * 151 % 251) as u8));
        bytes
    };
    let mut volume = Dx10Header::new_volume(4, 2, 3, D::R8G8B8A8_UNORM);
    volume.mipmap_count = std::num::NonZeroU32::new(2).expect("2");
    seeds.push(("volume-dx10-rgba8.dds".into(), bytes_of(Header::Dx10(volume.clone()), 104)));
    let legacy_volume = Header::Dx10(volume).to_dx9().expect("legacy volume");
    seeds.push(("volume-legacy-rgba8.dds".into(), bytes_of(Header::Dx9(legacy_volume), 104)));
    for (name, format, len) in [
        ("dx10-bc6h-uf16.dds", D::BC6H_UF16, 32),
        ("dx10-bc6h-sf16.dds", D::BC6H_SF16, 32),
        ("dx10-bc4-snorm.dds", D::BC4_SNORM, 16),
        ("dx10-bc5-snorm.dds", D::BC5_SNORM, 32),
        ("dx10-bc2-unorm-srgb.dds", D::BC2_UNORM_SRGB, 32),
        ("dx10-rgba16f.dds", D::R16G16B16A16_FLOAT, 5 * 4 * 8),
        ("dx10-rgba32f.dds", D::R32G32B32A32_FLOAT, 5 * 4 * 16),
        ("dx10-r11g11b10.dds", D::R11G11B10_FLOAT, 5 * 4 * 4),
        ("dx10-r9g9b9e5.dds", D::R9G9B9E5_SHAREDEXP, 5 * 4 * 4),
        ("dx10-r10g10b10a2.dds", D::R10G10B10A2_UNORM, 5 * 4 * 4),
        ("dx10-b5g6r5.dds", D::B5G6R5_UNORM, 5 * 4 * 2),
        ("dx10-b4g4r4a4.dds", D::B4G4R4A4_UNORM, 5 * 4 * 2),
        ("dx10-r8g8-snorm.dds", D::R8G8_SNORM, 5 * 4 * 2),
        ("dx10-r1.dds", D::R1_UNORM, 4),
        ("dx10-yuy2.dds", D::YUY2, 3 * 4 * 4),
        ("dx10-nv12.dds", D::NV12, 4 * 4 * 3 / 2),
        ("dx10-astc4x4.dds", D::ASTC_4X4_UNORM, 32),
    ] {
        let (w, h) = if format == D::NV12 {
            (4, 4)
        } else if format == D::R1_UNORM {
            (8, 4)
        } else {
            (5, 4)
        };
        seeds.push((name.into(), bytes_of(Header::Dx10(Dx10Header::new_image(w, h, format)), len)));
    }
    let mask = |flags, bits, r, g, b, a| {
        Dx9PixelFormat::Mask(MaskPixelFormat {
            flags,
            rgb_bit_count: bits,
            r_bit_mask: r,
            g_bit_mask: g,
            b_bit_mask: b,
            a_bit_mask: a,
        })
    };
    for (name, format, len) in [
        ("legacy-l8.dds", mask(PixelFormatFlags::LUMINANCE, RgbBitCount::Count8, 0xFF, 0, 0, 0), 12),
        ("legacy-a8l8.dds", mask(PixelFormatFlags::LUMINANCE_ALPHA, RgbBitCount::Count16, 0xFF, 0, 0, 0xFF00), 24),
        ("legacy-x1r5g5b5.dds", mask(PixelFormatFlags::RGB, RgbBitCount::Count16, 0x7C00, 0x3E0, 0x1F, 0), 24),
        ("legacy-r8g8b8.dds", mask(PixelFormatFlags::RGB, RgbBitCount::Count24, 0xFF0000, 0xFF00, 0xFF, 0), 36),
        ("legacy-a8.dds", mask(PixelFormatFlags::ALPHA, RgbBitCount::Count8, 0, 0, 0, 0xFF), 12),
        ("legacy-dxt2.dds", Dx9PixelFormat::FourCC(FourCC::DXT2), 16),
        ("legacy-rxgb.dds", Dx9PixelFormat::FourCC(FourCC::RXGB), 16),
        ("legacy-ati1.dds", Dx9PixelFormat::FourCC(FourCC::ATI1), 8),
        ("legacy-d3dfmt113.dds", Dx9PixelFormat::FourCC(FourCC(113)), 3 * 4 * 8),
    ] {
        seeds.push((name.into(), bytes_of(Header::Dx9(Dx9Header::new_image(3, 4, format)), len)));
    }
    let mut total = 0;
    for (name, bytes) in &seeds {
        // Every seed must parse: the fuzzer should start from valid files.
        DdsFile::parse(bytes, &DdsLimits::small()).unwrap_or_else(|e| panic!("seed {name}: {e}"));
        std::fs::write(dir.join(name), bytes).expect("write seed");
        total += bytes.len();
    }
    println!("wrote {} seeds, {total} bytes, to {}", seeds.len(), dir.display());
    assert!(total < 200_000);
}
