//! Hostile and broken files: every one refused with the right typed error,
//! quickly and before any large allocation (a file claiming 2^62 bytes of
//! texels would abort the test process if the reader tried to allocate it).
//! Also run on 32-bit targets (i686), where `usize` is 32 bits.

use std::time::{Duration, Instant};

use texel_core::RgbaImage;
use texel_core::dds::{
    DdsError, DdsFile, DdsLimits, EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind, HeaderProblem, NotDdsHint,
    Part, SurfaceName, encode_dds,
};

const DXT1: u32 = u32::from_le_bytes(*b"DXT1");
const DX10: u32 = u32::from_le_bytes(*b"DX10");
const FOURCC: u32 = 0x4;
const RGB_ALPHA: u32 = 0x41;
const MIPMAP_COUNT: u32 = 0x20000;
const DEPTH: u32 = 0x80_0000;
const CUBE_ALL: u32 = 0xFE00;
const VOLUME: u32 = 0x20_0000;

/// A raw header, field by field, so tests can write what no writer would.
#[derive(Clone)]
struct Raw {
    flags: u32,
    height: u32,
    width: u32,
    pitch: u32,
    depth: u32,
    mips: u32,
    pf_flags: u32,
    four_cc: u32,
    bits: u32,
    masks: [u32; 4],
    caps2: u32,
    /// dxgi_format, resource_dimension, misc_flag, array_size, misc_flags2.
    dx10: Option<[u32; 5]>,
}

impl Raw {
    fn bc1(width: u32, height: u32) -> Raw {
        Raw {
            flags: 0x1007 | MIPMAP_COUNT,
            height,
            width,
            pitch: 0,
            depth: 0,
            mips: 1,
            pf_flags: FOURCC,
            four_cc: DXT1,
            bits: 0,
            masks: [0; 4],
            caps2: 0,
            dx10: None,
        }
    }

    fn dx10(width: u32, height: u32, dxgi: u32) -> Raw {
        Raw { four_cc: DX10, dx10: Some([dxgi, 3, 0, 1, 0]), ..Raw::bc1(width, height) }
    }

    fn rgba8(width: u32, height: u32) -> Raw {
        Raw {
            pf_flags: RGB_ALPHA,
            four_cc: 0,
            bits: 32,
            masks: [0xFF, 0xFF00, 0xFF_0000, 0xFF00_0000],
            ..Raw::bc1(width, height)
        }
    }

    fn bytes(&self) -> Vec<u8> {
        let mut words = vec![124, self.flags, self.height, self.width, self.pitch, self.depth, self.mips];
        words.extend([0; 11]);
        words.extend([32, self.pf_flags, self.four_cc, self.bits]);
        words.extend(self.masks);
        words.extend([0x1000, self.caps2, 0, 0, 0]);
        if let Some(dx10) = self.dx10 {
            words.extend(dx10);
        }
        let mut bytes = b"DDS ".to_vec();
        bytes.extend(words.iter().flat_map(|w| w.to_le_bytes()));
        bytes
    }

    fn with_data(&self, len: usize) -> Vec<u8> {
        let mut bytes = self.bytes();
        bytes.resize(bytes.len() + len, 0x5A);
        bytes
    }
}

/// Parses with the default limits, timing it: hostile input is refused fast.
fn refuse(bytes: &[u8]) -> DdsError {
    refuse_with(bytes, &DdsLimits::default())
}

fn refuse_with(bytes: &[u8], limits: &DdsLimits) -> DdsError {
    let start = Instant::now();
    let result = DdsFile::parse(bytes, limits);
    let elapsed = start.elapsed();
    assert!(elapsed < Duration::from_millis(200), "took {elapsed:?}");
    match result {
        Ok(file) => panic!("expected a refusal, got a {} x {} {}", file.width(), file.height(), file.format_name()),
        Err(error) => {
            assert!(!error.to_string().is_empty());
            error
        }
    }
}

#[test]
fn empty_short_and_foreign_files() {
    assert_eq!(refuse(b""), DdsError::Empty);
    assert_eq!(refuse(b"").to_string(), "the file is empty");
    let png = refuse(b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR");
    assert!(matches!(png, DdsError::NotDds { .. }));
    assert_eq!(png.to_string(), "not a DDS file: it starts with 'PNG' instead of 'DDS ' (it looks like a PNG image)");
    assert!(matches!(refuse(b"\xFF\xD8\xFF\xE0 JFIF"), DdsError::NotDds { hint: NotDdsHint::Jpeg, .. }));
    assert!(matches!(refuse(b"dds "), DdsError::NotDds { .. }));
    assert!(matches!(refuse(b"X"), DdsError::NotDds { .. }));
    for len in [1, 3, 4, 100, 127] {
        let bytes = &Raw::bc1(4, 4).with_data(8)[..len];
        assert_eq!(refuse(bytes), DdsError::TruncatedHeader { len: len as u64 }, "{len} bytes");
    }
}

#[test]
fn dx10_header_missing() {
    let raw = Raw::dx10(4, 4, 98);
    let legacy_part = &raw.bytes()[..128];
    assert_eq!(refuse(legacy_part), DdsError::MissingDx10Header { len: 128 });
    assert!(refuse(&raw.bytes()[..140]).to_string().contains("DX10 header"));
}

#[test]
fn huge_dimensions() {
    let error = refuse(&Raw::bc1(1 << 31, 1 << 31).with_data(64));
    assert!(matches!(error, DdsError::TooLarge { width: 2_147_483_648, .. }), "{error}");
    assert_eq!(
        error.to_string(),
        "this file says it is 2147483648 x 2147483648, but the largest side allowed is 16384 texels"
    );
    assert!(matches!(refuse(&Raw::rgba8(16385, 1).with_data(64)), DdsError::TooLarge { .. }));
    let volume = Raw { flags: 0x1007 | DEPTH, depth: 1 << 31, caps2: VOLUME, ..Raw::rgba8(4, 4) };
    assert!(matches!(refuse(&volume.with_data(64)), DdsError::TooLarge { depth: 2_147_483_648, .. }));

    // With every cap lifted, the checked arithmetic itself refuses: 2^32-1 squared
    // RGBA32F texels are 2^68 bytes, more than u64 holds.
    let no_caps = DdsLimits { max_dimension: u32::MAX, max_array_layers: u32::MAX, max_decoded_bytes: u64::MAX };
    let error = refuse_with(&Raw::dx10(u32::MAX, u32::MAX, 2).with_data(64), &no_caps);
    assert!(matches!(error, DdsError::SizeOverflow { .. }), "{error}");
    let error = refuse_with(&Raw::bc1(1 << 31, 1 << 31).with_data(64), &no_caps);
    assert!(matches!(error, DdsError::SizeOverflow { .. }), "2^62 texels decode to 2^64 bytes: {error}");
    // Fits u64 but not the file: refused as truncated, never allocated.
    let error = refuse_with(&Raw::bc1(1 << 30, 1 << 30).with_data(64), &no_caps);
    assert!(matches!(error, DdsError::Truncated { needed: 576_460_752_303_423_488, left: 64, .. }), "{error}");
}

#[test]
fn zero_dimensions() {
    assert!(matches!(refuse(&Raw::bc1(0, 4).with_data(64)), DdsError::ZeroSize { width: 0, .. }));
    assert!(matches!(refuse(&Raw::bc1(4, 0).with_data(64)), DdsError::ZeroSize { height: 0, .. }));
    let volume = Raw { flags: 0x1007 | DEPTH, depth: 0, caps2: VOLUME, ..Raw::rgba8(4, 4) };
    assert!(matches!(refuse(&volume.with_data(64)), DdsError::ZeroSize { depth: 0, .. }));
}

#[test]
fn too_many_mips() {
    let error = refuse(&Raw { mips: 255, ..Raw::bc1(256, 256) }.with_data(1 << 16));
    assert_eq!(error, DdsError::TooManyMips { mips: 255, size: "256 x 256".into(), max: 9 });
    assert_eq!(error.to_string(), "this file says it has 255 mip levels, but a 256 x 256 texture can have at most 9");
    assert!(matches!(
        refuse(&Raw { mips: u32::MAX, ..Raw::bc1(1, 1) }.with_data(8)),
        DdsError::TooManyMips { max: 1, .. }
    ));
    // A full chain is fine; one more is not.
    assert!(DdsFile::parse(&Raw { mips: 9, ..Raw::bc1(256, 256) }.with_data(43704), &DdsLimits::default()).is_ok());
    assert!(matches!(refuse(&Raw { mips: 10, ..Raw::bc1(256, 256) }.with_data(43712)), DdsError::TooManyMips { .. }));
}

#[test]
fn too_many_array_layers() {
    let mut raw = Raw::dx10(4, 4, 71);
    raw.dx10 = Some([71, 3, 0, 1 << 24, 0]);
    let error = refuse(&raw.with_data(64));
    assert!(matches!(error, DdsError::TooManyLayers { layers: 16_777_216, max: 2048, .. }), "{error}");
    // A cube array counts faces: 400 cubes are 2400 slices.
    raw.dx10 = Some([71, 3, 0x4, 400, 0]);
    assert!(matches!(
        refuse(&raw.with_data(64)),
        DdsError::TooManyLayers { layers: 2400, array_size: 400, cube_faces: Some(6), .. }
    ));
    // Caps lifted: 2^24 layers of 8 bytes are 128 MiB the file does not have.
    let no_caps = DdsLimits { max_array_layers: u32::MAX, ..DdsLimits::default() };
    raw.dx10 = Some([71, 3, 0, 1 << 24, 0]);
    let error = refuse_with(&raw.with_data(64), &no_caps);
    assert_eq!(error.to_string(), "BC1_UNORM data is truncated: layer 8, level 0 needs 8 bytes, the file has 0 left");
    raw.dx10 = Some([71, 3, 0, u32::MAX, 0]);
    let cube_overflow = DdsLimits { max_array_layers: u32::MAX, max_decoded_bytes: u64::MAX, ..DdsLimits::default() };
    assert!(matches!(refuse_with(&raw.with_data(64), &cube_overflow), DdsError::Truncated { .. }));
}

#[test]
fn truncated_data_names_the_level() {
    // BC7 256 x 256 with 9 mips: levels of 65536, 16384, 4096, 1024, ... bytes.
    let raw = Raw { mips: 9, ..Raw::dx10(256, 256, 98) };
    let error = refuse(&raw.with_data(65536 + 16384 + 4096 + 512));
    assert_eq!(
        error,
        DdsError::Truncated {
            format: "BC7_UNORM".into(),
            surface: SurfaceName::Level { level: 3 },
            needed: 1024,
            left: 512
        }
    );
    assert_eq!(error.to_string(), "BC7_UNORM data is truncated: level 3 needs 1024 bytes, the file has 512 left");
    // A cube map missing its last face.
    let cube = Raw { caps2: CUBE_ALL, ..Raw::bc1(4, 4) };
    assert_eq!(
        refuse(&cube.with_data(8 * 5)).to_string(),
        "BC1_UNORM data is truncated: face 5 (-Z), level 0 needs 8 bytes, the file has 0 left"
    );
    // Every prefix of a real file is refused, none panics.
    let image = RgbaImage::new(9, 7).expect("small");
    let options = EncodeOptions {
        format: EncodeFormat::Bc3,
        srgb: false,
        mips: true,
        header: HeaderKind::Dx10,
        cube: false,
        quality: EncodeQuality::Fast,
    };
    let bytes = encode_dds(&[image], &options).expect("encodes");
    for len in 0..bytes.len() {
        assert!(DdsFile::parse(&bytes[..len], &DdsLimits::default()).is_err(), "{len} of {} bytes", bytes.len());
    }
    assert!(DdsFile::parse(&bytes, &DdsLimits::default()).is_ok());
}

#[test]
fn decoded_size_is_capped() {
    // 16384^2 RGBA32F is 4 GiB decoded: over the 1 GiB default, refused before the length check.
    let error = refuse(&Raw::dx10(16384, 16384, 2).with_data(64));
    assert_eq!(error, DdsError::DecodedTooLarge { bytes: 1 << 32, max: 1 << 30 });
    let small = DdsLimits { max_decoded_bytes: 1000, ..DdsLimits::default() };
    assert!(matches!(
        refuse_with(&Raw::rgba8(16, 16).with_data(1024), &small),
        DdsError::DecodedTooLarge { bytes: 1024, .. }
    ));
}

#[test]
fn overflowing_or_lying_pitch_is_ignored() {
    // The pitch field is a hint; sizes come from the format. 0xFFFFFFFF changes nothing.
    let bytes = Raw { pitch: u32::MAX, flags: 0x1007 | 0x8, ..Raw::rgba8(3, 2) }.with_data(24);
    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("the pitch field is not trusted");
    assert_eq!(file.surface_bytes(0, 0, 0).expect("level 0").len(), 24);
    let bytes = Raw { pitch: u32::MAX, ..Raw::dx10(1 << 14, 1 << 14, 2) }.with_data(64);
    assert!(matches!(refuse(&bytes), DdsError::DecodedTooLarge { .. }));
}

#[test]
fn malformed_headers() {
    let mut bytes = Raw::bc1(4, 4).with_data(8);
    bytes[4] = 100; // header size
    assert!(matches!(refuse(&bytes), DdsError::InvalidHeader { reason: HeaderProblem::HeaderSize(100) }));
    assert!(matches!(refuse(&Raw::dx10(4, 4, 250).with_data(16)), DdsError::InvalidHeader { .. }));
    let mut raw = Raw::dx10(4, 4, 98);
    raw.dx10 = Some([98, 7, 0, 1, 0]); // resource dimension 7
    assert!(matches!(refuse(&raw.with_data(16)), DdsError::InvalidHeader { .. }));
    raw.dx10 = Some([98, 4, 0x4, 1, 0]); // a 3D cube map
    assert!(matches!(refuse(&raw.with_data(16)), DdsError::InvalidHeader { .. }));
    let both = Raw { caps2: CUBE_ALL | VOLUME, ..Raw::bc1(4, 4) };
    assert!(matches!(refuse(&both.with_data(64)), DdsError::InvalidHeader { .. }));
    let no_faces = Raw { caps2: 0x200, ..Raw::bc1(4, 4) };
    assert!(matches!(refuse(&no_faces.with_data(64)), DdsError::InvalidHeader { .. }));
    let odd_bits = Raw { bits: 12, ..Raw::rgba8(4, 4) };
    assert!(matches!(refuse(&odd_bits.with_data(64)), DdsError::InvalidHeader { .. }));
}

#[test]
fn unsupported_formats_say_which() {
    let error = refuse(&Raw::dx10(4, 4, 42).with_data(64)); // R32_UINT
    assert!(matches!(error, DdsError::UnsupportedFormat { .. }));
    assert!(error.to_string().contains("R32_UINT") && error.to_string().contains("integer"), "{error}");
    let atc = Raw { four_cc: u32::from_le_bytes(*b"ATC "), ..Raw::bc1(4, 4) };
    assert!(refuse(&atc.with_data(64)).to_string().contains("'ATC '"));
    let no_channels = Raw { masks: [0; 4], ..Raw::rgba8(4, 4) };
    assert!(matches!(refuse(&no_channels.with_data(64)), DdsError::UnsupportedFormat { .. }));
    let bump = Raw { pf_flags: 0x80000, bits: 16, masks: [0xF, 0xF0, 0, 0], ..Raw::rgba8(4, 4) };
    assert!(matches!(refuse(&bump.with_data(64)), DdsError::UnsupportedFormat { .. }));
}

#[test]
fn out_of_range_requests_are_errors() {
    let file = DdsFile::parse(&Raw { mips: 3, ..Raw::bc1(4, 4) }.with_data(24), &DdsLimits::default()).expect("parses");
    assert!(matches!(file.decode(0, 0, 3, 0), Err(DdsError::OutOfRange { what: Part::MipLevel, index: 3, count: 3 })));
    assert!(matches!(file.decode(1, 0, 0, 0), Err(DdsError::OutOfRange { what: Part::ArrayLayer, .. })));
    assert!(matches!(file.decode(0, 1, 0, 0), Err(DdsError::OutOfRange { what: Part::CubeFace, .. })));
    assert!(matches!(file.decode(0, 0, 0, 1), Err(DdsError::OutOfRange { what: Part::DepthSlice, .. })));
    assert!(matches!(file.surface_bytes(0, 0, u32::MAX), Err(DdsError::OutOfRange { .. })));
}

/// Deterministic mutations of valid files (a few thousand): parse and decode
/// every surface; nothing may panic. The fuzz target does this at scale.
#[test]
fn mutated_files_never_panic() {
    let mut seeds = Vec::new();
    let image = RgbaImage::from_pixels(6, 5, (0..120).map(|i| (i * 37 % 256) as u8).collect()).expect("image");
    for format in EncodeFormat::ALL {
        for header in [HeaderKind::Legacy, HeaderKind::Dx10] {
            let options =
                EncodeOptions { format, srgb: false, mips: true, header, cube: false, quality: EncodeQuality::Fast };
            if let Ok(bytes) = encode_dds(std::slice::from_ref(&image), &options) {
                seeds.push(bytes);
            }
        }
    }
    let mut state = 0x1234_5678_9abc_def0u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let limits = DdsLimits::small();
    let mut decoded = 0;
    for round in 0..4000 {
        let mut bytes = seeds[round % seeds.len()].clone();
        for _ in 0..1 + next() % 4 {
            let at = (next() % 160) as usize % bytes.len();
            match next() % 3 {
                0 => bytes[at] = next() as u8,
                1 => bytes[at] ^= 1 << (next() % 8),
                _ => bytes.truncate(at.max(1)),
            }
        }
        if let Ok(file) = DdsFile::parse(&bytes, &limits) {
            for layer in 0..file.array_size().min(8) {
                for face in 0..file.faces() {
                    for mip in 0..file.mip_levels() {
                        let (_, _, depth) = file.mip_size(mip);
                        for slice in 0..depth.min(8) {
                            if file.decode(layer, face, mip, slice).is_ok() {
                                decoded += 1;
                            }
                        }
                    }
                }
            }
            let _ = file.info();
        }
    }
    assert!(decoded > 100, "some mutants still decode ({decoded})");
}
