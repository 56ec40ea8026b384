//! Writer -> reader round trips of texture arrays, cubes and cube arrays, and
//! reader checks on layouts the writer does not make: volumes (built with the
//! dds crate's header writer) and trailing data after the last surface.

mod common;

use common::{bcdec_reference, errors, options, pattern, rgba8, with_header};
use texel_core::RgbaImage;
use texel_core::dds::{
    DdsError, DdsFile, DdsLimits, DecodedPixels, EncodeFormat, EncodeOptions, HeaderKind, Part, TextureKind, encode_dds,
};
use texel_core::mip::{ColorSpace, MipChain};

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
    assert!(matches!(file.decode(3, 0, 0, 0), Err(DdsError::OutOfRange { what: Part::ArrayLayer, .. })));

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
    assert!(matches!(file.decode(0, 0, 1, 1), Err(DdsError::OutOfRange { what: Part::DepthSlice, .. })));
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
