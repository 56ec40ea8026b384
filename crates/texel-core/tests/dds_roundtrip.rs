//! Writer -> reader round trips for every format and header the writer
//! supports, the writer's refusals, and the fuzz seed corpus. Arrays, cubes,
//! volumes and trailing data are in `dds_roundtrip_layouts.rs`; formats only
//! the reader handles (luminance, R/RG, float) in `dds_reader_formats.rs`.
//!
//! Uncompressed formats must come back exactly. BC formats are lossy: the
//! decode must equal `bcdec_rs` run directly on the stored blocks (so the
//! reader assembles blocks and clips edges right), and must stay within the
//! documented error of the source (see `BC_TOLERANCES`).

mod common;

use common::{bcdec_reference, errors, options, pattern, rgba8, with_header};
use texel_core::RgbaImage;
use texel_core::dds::{
    DdsError, DdsFile, DdsLimits, DxgiFormat, EncodeFormat, EncodeOptions, HeaderKind, encode_dds, write_dds,
};
use texel_core::image::srgb;
use texel_core::mip::{ColorSpace, MipChain};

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

/// The channels a format keeps: BC1 drops alpha, BC5 keeps red and green.
fn kept_channels(format: EncodeFormat) -> &'static [usize] {
    match format {
        EncodeFormat::Bc1 => &[0, 1, 2],
        EncodeFormat::Bc5 => &[0, 1],
        _ => &[0, 1, 2, 3],
    }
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
