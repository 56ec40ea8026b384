//! `assets/textures/*.dds`: the lecture's textures, made by our own code
//! (texel-core's procedural generators and mip chains, its DDS writer), in
//! the formats the lecture uses: BC1 / BC3 colour maps, BC3, BC5 and
//! uncompressed normal maps, a checkerboard and a coloured-mip texture; and
//! the DDS viewer's sample files of every kind (cube, array, volume, BC7).
//!
//! Everything here is deterministic (no clocks, no threads, fixed seeds in
//! the generators), so regenerating gives the same bytes and `git status`
//! stays clean unless a generator really changed.

use anyhow::Context;
use std::path::Path;
use texel_core::dds::{EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind, write_dds};
use texel_core::mip::{ColorSpace, MipChain};
use texel_core::{RgbaImage, lab, normal_map, procedural};

/// Colour maps at the book's 512 (BC1 keeps them at 4 bits a texel);
/// normal maps, the checker and the coloured mips at 256 so the set stays
/// around 2 MB.
const COLOUR_SIZE: u32 = 512;
const SMALL_SIZE: u32 = 256;

/// One asset: its file name, what it is, and its bytes.
pub struct Asset {
    pub name: &'static str,
    pub what: &'static str,
    pub bytes: Vec<u8>,
}

fn options(format: EncodeFormat, srgb: bool, header: HeaderKind) -> EncodeOptions {
    EncodeOptions { format, srgb, mips: false, header, cube: false, quality: EncodeQuality::Normal }
}

/// A colour map: sRGB, mips averaged in linear light, DX10 header (a
/// legacy header cannot say `*_SRGB`, and a shader would then get the
/// sRGB bytes as if they were linear).
fn colour(name: &'static str, what: &'static str, image: RgbaImage, format: EncodeFormat) -> anyhow::Result<Asset> {
    let chain = MipChain::generate(image, ColorSpace::Srgb)?;
    let bytes = write_dds(&[chain.levels], &options(format, true, HeaderKind::Dx10))?;
    Ok(Asset { name, what, bytes })
}

/// A normal map: UNORM (the shader does 2c - 1 on the stored values), mips
/// from `normal_map::mip_chain` (renormalised per level, gloss averaged).
fn normals(
    name: &'static str,
    what: &'static str,
    chain: &MipChain,
    format: EncodeFormat,
    header: HeaderKind,
) -> anyhow::Result<Asset> {
    let bytes = write_dds(std::slice::from_ref(&chain.levels), &options(format, false, header))?;
    Ok(Asset { name, what, bytes })
}

/// Every asset, in memory.
pub fn generate() -> anyhow::Result<Vec<Asset>> {
    let bricks_nmap = normal_map::mip_chain(procedural::bricks_normal_map(SMALL_SIZE)?)?;
    let tile_nmap = normal_map::mip_chain(procedural::tile_normal_map(SMALL_SIZE)?)?;
    let coloured = lab::coloured_mips(SMALL_SIZE)?;
    let mut assets = vec![
        colour("wood_crate.dds", "WoodCrate, BC1 sRGB", procedural::wood_crate(COLOUR_SIZE)?, EncodeFormat::Bc1)?,
        colour("grass.dds", "grass, BC1 sRGB", procedural::grass(COLOUR_SIZE)?, EncodeFormat::Bc1)?,
        colour("water.dds", "water, BC3 sRGB", procedural::water(COLOUR_SIZE)?, EncodeFormat::Bc3)?,
        colour("stone.dds", "stone0, BC1 sRGB", procedural::stone(COLOUR_SIZE)?, EncodeFormat::Bc1)?,
        colour("bricks.dds", "bricks0, BC1 sRGB", procedural::bricks(COLOUR_SIZE)?, EncodeFormat::Bc1)?,
        // Luna's loaders read legacy DXT5: keep one normal map in that header.
        normals(
            "bricks_nmap.dds",
            "bricks normal map + gloss alpha, BC3 (DXT5)",
            &bricks_nmap,
            EncodeFormat::Bc3,
            HeaderKind::Legacy,
        )?,
        normals(
            "bricks_nmap_rgba8.dds",
            "bricks normal map + gloss alpha, uncompressed RGBA8",
            &bricks_nmap,
            EncodeFormat::Rgba8,
            HeaderKind::Dx10,
        )?,
        colour("tile.dds", "tile0, BC1 sRGB", procedural::tile(COLOUR_SIZE)?, EncodeFormat::Bc1)?,
        normals(
            "tile_nmap.dds",
            "tile normal map + gloss alpha, BC3",
            &tile_nmap,
            EncodeFormat::Bc3,
            HeaderKind::Dx10,
        )?,
        normals(
            "tile_nmap_bc5.dds",
            "tile normal map, BC5 two-channel (z rebuilt in the shader, no gloss)",
            &tile_nmap,
            EncodeFormat::Bc5,
            HeaderKind::Dx10,
        )?,
        colour(
            "checkerboard.dds",
            "checkerboard 8 x 8 cells, BC1 sRGB",
            lab::checker(SMALL_SIZE, 8)?,
            EncodeFormat::Bc1,
        )?,
        // Each level its own colour: written level by level, not box-filtered.
        Asset {
            name: "coloured_mips.dds",
            what: "coloured mips (each level its own colour), RGBA8 sRGB",
            bytes: write_dds(&[coloured.levels], &options(EncodeFormat::Rgba8, true, HeaderKind::Dx10))?,
        },
    ];
    // The DDS viewer's sample files: a cube, an array, a volume and BC7 (texel_core::dds::samples).
    for (name, what) in texel_core::dds::samples::SAMPLES {
        assets.push(Asset { name, what, bytes: texel_core::dds::samples::generate(name)? });
    }
    Ok(assets)
}

/// Writes every asset into `dir`, printing each size and the total.
pub fn write_all(dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut total = 0usize;
    for asset in generate()? {
        let path = dir.join(asset.name);
        std::fs::write(&path, &asset.bytes).with_context(|| format!("writing {}", path.display()))?;
        println!("xtask: assets/textures/{:<22} {:>9} bytes  {}", asset.name, asset.bytes.len(), asset.what);
        total += asset.bytes.len();
    }
    println!("xtask: assets/textures: {total} bytes in all ({:.2} MiB)", total as f64 / (1024.0 * 1024.0));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::dds::{DdsFile, DdsLimits};

    /// The committed files are what the generator makes now; if this fails
    /// after a change to a generator, run `cargo xtask assets` and commit.
    #[test]
    fn committed_assets_match_the_generator() {
        let dir = crate::install::root().join("assets/textures");
        for asset in generate().expect("generate") {
            let on_disk = std::fs::read(dir.join(asset.name)).unwrap_or_else(|e| {
                panic!("assets/textures/{} is missing ({e}); run `cargo xtask assets`", asset.name)
            });
            assert!(
                on_disk == asset.bytes,
                "assets/textures/{} differs from what the generator makes; run `cargo xtask assets`",
                asset.name
            );
            DdsFile::parse(&asset.bytes, &DdsLimits::default()).expect("our own file parses");
        }
    }

    #[test]
    fn generating_twice_gives_the_same_bytes() {
        let first: Vec<Vec<u8>> = generate().expect("generate").into_iter().map(|a| a.bytes).collect();
        let second: Vec<Vec<u8>> = generate().expect("generate").into_iter().map(|a| a.bytes).collect();
        assert!(first == second);
    }
}
