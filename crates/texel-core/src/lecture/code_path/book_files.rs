//! The textures the book's demos load: each one's key in `mTextures` and
//! its file in the book's Textures folder, in SRV heap order, and the
//! scene's material (or texture) that stands in for it. A scene's texture
//! that is its own stand-in is shown under the book's key and file; any
//! other (a coloured chain, an opened file) under its own name, in the
//! slot of the book's texture it replaces.

use super::Demo;

/// One texture of a book demo.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BookTexture {
    /// The key in `mTextures` and the `Texture::Name`: `woodCrateTex`.
    pub key: &'static str,
    /// The file without `.dds`, in `../../Textures/`: `WoodCrate01`.
    pub file: &'static str,
    /// The name of the scene's texture that stands in for it: `wood_crate`.
    pub stand_in: &'static str,
}

const fn texture(key: &'static str, file: &'static str, stand_in: &'static str) -> BookTexture {
    BookTexture { key, file, stand_in }
}

const CRATE: [BookTexture; 1] = [texture("woodCrateTex", "WoodCrate01", "wood_crate")];
const TEX_COLUMNS: [BookTexture; 3] = [
    texture("bricksTex", "bricks", "bricks0"),
    texture("stoneTex", "stone", "stone0"),
    texture("tileTex", "tile", "tile0"),
];
/// TexWaves' box ("wirefence") loads WoodCrate01.dds under the key fenceTex.
const TEX_WAVES: [BookTexture; 3] = [
    texture("grassTex", "grass", "grass"),
    texture("waterTex", "water1", "water"),
    texture("fenceTex", "WoodCrate01", "wood_crate"),
];
/// NormalMap's 2D maps in heap order, then the sky's cube map.
const NORMAL_MAP: [BookTexture; 7] = [
    texture("bricksDiffuseMap", "bricks2", "bricks"),
    texture("bricksNormalMap", "bricks2_nmap", "bricks_nmap"),
    texture("tileDiffuseMap", "tile", "tile"),
    texture("tileNormalMap", "tile_nmap", "tile_nmap"),
    texture("defaultDiffuseMap", "white1x1", "white1x1"),
    texture("defaultNormalMap", "default_nmap", "default_nmap"),
    texture("skyCubeMap", "snowcube1024", "sky_cube"),
];

/// The textures `demo`'s LoadTextures loads, in heap order.
pub fn book_textures(demo: Demo) -> &'static [BookTexture] {
    match demo {
        Demo::Crate => &CRATE,
        Demo::TexColumns => &TEX_COLUMNS,
        Demo::TexWaves => &TEX_WAVES,
        Demo::NormalMap => &NORMAL_MAP,
    }
}

/// The book's texture that `name` (a scene texture's name) stands in for in `demo`.
pub fn stand_in_for(demo: Demo, name: &str) -> Option<BookTexture> {
    book_textures(demo).iter().copied().find(|t| t.stand_in == name)
}
