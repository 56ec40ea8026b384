//! The committed `assets/textures/*.dds` (made by `cargo xtask assets`):
//! each one is there, reads, has the format the lecture uses, a full mip
//! chain, and every level of every surface decodes.

use std::path::{Path, PathBuf};
use texel_core::dds::{DdsFile, DdsLimits, DecodedPixels, max_mip_levels};

fn textures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/textures")
}

fn open(name: &str) -> DdsFile {
    let path = textures().join(name);
    let bytes = std::fs::read(&path)
        .unwrap_or_else(|e| panic!("{} is missing ({e}); run `cargo xtask assets`", path.display()));
    DdsFile::parse_owned(bytes, &DdsLimits::default()).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// (file, DXGI format name, side).
const EXPECTED: [(&str, &str, u32); 12] = [
    ("wood_crate.dds", "BC1_UNORM_SRGB", 512),
    ("grass.dds", "BC1_UNORM_SRGB", 512),
    ("water.dds", "BC3_UNORM_SRGB", 512),
    ("stone.dds", "BC1_UNORM_SRGB", 512),
    ("bricks.dds", "BC1_UNORM_SRGB", 512),
    ("bricks_nmap.dds", "BC3_UNORM", 256),
    ("bricks_nmap_rgba8.dds", "R8G8B8A8_UNORM", 256),
    ("tile.dds", "BC1_UNORM_SRGB", 512),
    ("tile_nmap.dds", "BC3_UNORM", 256),
    ("tile_nmap_bc5.dds", "BC5_UNORM", 256),
    ("checkerboard.dds", "BC1_UNORM_SRGB", 256),
    ("coloured_mips.dds", "R8G8B8A8_UNORM_SRGB", 256),
];

#[test]
fn every_asset_decodes_with_a_full_mip_chain() {
    let mut total = 0u64;
    for (name, format, side) in EXPECTED {
        let file = open(name);
        let info = file.info();
        assert_eq!(info.format, format, "{name}");
        assert_eq!((info.width, info.height, info.depth), (side, side, 1), "{name}");
        assert_eq!(info.mip_levels, max_mip_levels(side, side, 1), "{name}: not a full mip chain");
        assert_eq!((info.array_size, info.is_cube, info.is_volume), (1, false, false), "{name}");
        assert_eq!(info.trailing_bytes, 0, "{name}");
        for mip in 0..file.mip_levels() {
            let decoded = file.decode(0, 0, mip, 0).unwrap_or_else(|e| panic!("{name} mip {mip}: {e}"));
            assert_eq!((decoded.width, decoded.height), ((side >> mip).max(1), (side >> mip).max(1)));
            let DecodedPixels::Rgba8 { srgb, pixels } = decoded.pixels else { panic!("{name}: not RGBA8") };
            assert_eq!(srgb, format.ends_with("_SRGB"), "{name}");
            assert!(pixels.chunks_exact(4).any(|p| p != [0, 0, 0, 0]), "{name} mip {mip} is empty");
        }
        total += std::fs::metadata(textures().join(name)).map(|m| m.len()).unwrap_or(0);
    }
    println!("assets/textures: {total} bytes");
    assert!(total < 4 << 20, "the committed textures should stay a few MB, they are {total} bytes");
}

#[test]
fn normal_maps_hold_unit_vectors_at_every_level() {
    for name in ["bricks_nmap.dds", "bricks_nmap_rgba8.dds", "tile_nmap.dds"] {
        let file = open(name);
        for mip in 0..file.mip_levels() {
            let decoded = file.decode(0, 0, mip, 0).expect("decode");
            let DecodedPixels::Rgba8 { pixels, .. } = decoded.pixels else { panic!("{name}: not RGBA8") };
            let worst = pixels
                .chunks_exact(4)
                .map(|p| {
                    let v = |c: u8| 2.0 * f32::from(c) / 255.0 - 1.0;
                    (v(p[0]).powi(2) + v(p[1]).powi(2) + v(p[2]).powi(2)).sqrt()
                })
                .fold(0.0f32, |worst, len| worst.max((len - 1.0).abs()));
            // Renormalised per level, so mips stay unit length (BC3 colour quantisation aside).
            let tolerance = if name.contains("rgba8") { 0.02 } else { 0.12 };
            assert!(worst <= tolerance, "{name} mip {mip}: a normal is {worst} away from unit length");
        }
    }
}

#[test]
fn coloured_mips_keep_one_colour_per_level() {
    let file = open("coloured_mips.dds");
    let mut previous = None;
    for mip in 0..7 {
        let decoded = file.decode(0, 0, mip, 0).expect("decode");
        let DecodedPixels::Rgba8 { pixels, .. } = decoded.pixels else { panic!("not RGBA8") };
        let first = [pixels[0], pixels[1], pixels[2]];
        assert_eq!(first, texel_core::lab::MIP_COLOURS[mip as usize], "level {mip}");
        assert_ne!(Some(first), previous, "level {mip} repeats the colour above it");
        previous = Some(first);
    }
}
