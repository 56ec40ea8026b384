//! Textures a user opens (PNG, JPEG, DDS) turned into what a scene binds:
//! colour maps in sRGB with a linear-light mip chain (or a DDS file's own
//! chain, as stored), normal maps in UNORM with renormalised mips.

use crate::context::GpuContext;
use crate::error::{FileError, RenderError};
use crate::opened::{FileFacts, OpenedFile, UploadFacts};
use crate::sampling::SampledTexture;
use texel_core::RgbaImage;
use texel_core::dds::{DdsFile, DdsLimits};
use texel_core::mip::{ColorSpace, MipChain};

/// The largest side accepted from a PNG or JPEG before decoding it (a DDS
/// file is checked by its own limits).
const MAX_IMAGE_SIDE: u32 = 16384;

/// A decoded file: its levels (one for PNG/JPEG) and whether they are sRGB.
pub struct TextureFile {
    pub levels: Vec<RgbaImage>,
    pub srgb: bool,
    /// What it is ("PNG 512 x 512" / "DDS BC1_UNORM_SRGB 256 x 256, 9 mips").
    pub description: FileFacts,
    /// Only red and green are stored (BC5, R8G8): a normal map's z must be
    /// reconstructed.
    pub two_channel: bool,
    /// A plain 2D DDS file, uploaded as stored (natively where it can) when
    /// used as a colour map.
    dds: Option<DdsFile>,
    /// The file's name, for refusals.
    name: String,
}

/// The refusal for a file that holds no image.
fn no_image(name: &str) -> RenderError {
    FileError::NoImage { name: name.to_owned() }.into()
}

/// Whether a file name says it holds a normal map (`*_n.png`, `*normal*`, `*_nrm*`).
pub fn looks_like_normal_map(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    let stem = lower.rsplit_once('.').map_or(lower.as_str(), |(stem, _)| stem);
    stem.contains("normal")
        || stem.ends_with("_n")
        || stem.ends_with("-n")
        || stem.contains("_nrm")
        || stem.ends_with("_nm")
}

/// A PNG, JPEG or DDS file the user opened in `scene`, decoded and uploaded
/// as a colour map. Returns the texture and what the file is and how it
/// went up, for the scene's message.
pub fn open_colour(
    gpu: &GpuContext,
    scene: &str,
    name: &str,
    bytes: Vec<u8>,
) -> Result<(SampledTexture, OpenedFile), RenderError> {
    let file = decode(name, bytes)?;
    let facts = file.description.clone();
    let (texture, upload) = file.upload_colour(gpu, &crate::gpu::label(scene, &format!("opened::{name}")))?;
    Ok((texture, OpenedFile { name: name.to_owned(), facts, upload: Some(upload) }))
}

/// A PNG, JPEG or DDS file the user opened, as a lit material's diffuse
/// texture: a DDS goes up as its header says (a format without _SRGB is
/// never decoded as sRGB); a PNG or JPEG has no DXGI format, so it follows
/// the scene's colour space as the textures made in code do (as the book:
/// `R8G8B8A8_UNORM`, what `texconv -f R8G8B8A8_UNORM` makes of it).
pub fn open_colour_source(
    gpu: &GpuContext,
    scene: &str,
    name: &str,
    bytes: Vec<u8>,
) -> Result<(crate::material_texture::TextureSource, OpenedFile), RenderError> {
    use crate::material_texture::TextureSource;
    let file = decode(name, bytes)?;
    let facts = file.description.clone();
    let opened = |upload| OpenedFile { name: name.to_owned(), facts, upload: Some(upload) };
    if file.dds.is_some() {
        let (texture, upload) = file.upload_colour(gpu, &crate::gpu::label(scene, &format!("opened::{name}")))?;
        return Ok((TextureSource::Stored(texture), opened(upload)));
    }
    let base = file.levels.into_iter().next().ok_or_else(|| no_image(name))?;
    let max = gpu.caps.max_texture_side;
    if base.width > max || base.height > max {
        return Err(RenderError::TargetTooLarge { width: base.width, height: base.height, max });
    }
    Ok((TextureSource::Image(std::sync::Arc::new(base)), opened(UploadFacts::AsColourSpace)))
}

/// A PNG or JPEG file's size from its header, without decoding it (`None`
/// for a DDS file or bytes that are not an image).
pub fn image_size(bytes: &[u8]) -> Option<(u32, u32)> {
    if bytes.starts_with(b"DDS ") {
        return None;
    }
    image::ImageReader::new(std::io::Cursor::new(bytes)).with_guessed_format().ok()?.into_dimensions().ok()
}

/// The image scaled down (keeping its aspect) so neither side exceeds
/// `max_side`, as a PNG file: what the app opens when the user accepts its
/// offer for an image larger than the device allows.
pub fn fit_within(name: &str, bytes: Vec<u8>, max_side: u32) -> Result<(String, Vec<u8>), RenderError> {
    let file = decode(name, bytes)?;
    let base = file.levels.into_iter().next().ok_or_else(|| no_image(name))?;
    let scale = f64::from(max_side.max(1)) / f64::from(base.width.max(base.height));
    let width = ((f64::from(base.width) * scale).floor() as u32).clamp(1, max_side);
    let height = ((f64::from(base.height) * scale).floor() as u32).clamp(1, max_side);
    let source = image::RgbaImage::from_raw(base.width, base.height, base.pixels)
        .ok_or_else(|| FileError::WrongByteCount { name: name.to_owned() })?;
    let scaled = image::imageops::resize(&source, width, height, image::imageops::FilterType::Triangle);
    let mut png = Vec::new();
    image::ImageEncoder::write_image(
        image::codecs::png::PngEncoder::new(&mut png),
        scaled.as_raw(),
        width,
        height,
        image::ExtendedColorType::Rgba8,
    )
    .map_err(|e| FileError::NotScaled { name: name.to_owned(), detail: e.to_string() })?;
    let stem = name.rsplit_once('.').map_or(name, |(stem, _)| stem);
    Ok((format!("{stem}-{width}x{height}.png"), png))
}

/// A PNG, JPEG or DDS file decoded; refused with its `name` when it is none of them or broken.
pub fn decode(name: &str, bytes: Vec<u8>) -> Result<TextureFile, RenderError> {
    let not_opened = |error| FileError::NotOpened { name: name.to_owned(), error };
    if bytes.starts_with(b"DDS ") {
        let file = DdsFile::parse_owned(bytes, &DdsLimits::default()).map_err(not_opened)?;
        let mut levels = Vec::new();
        for mip in 0..file.mip_levels() {
            levels.push(file.decode(0, 0, mip, 0).and_then(|image| image.to_rgba_image(0.0)).map_err(not_opened)?);
        }
        let format = file.format_name();
        let description = FileFacts::Dds {
            format: format.to_owned(),
            width: file.width(),
            height: file.height(),
            depth: file.depth(),
            mips: file.mip_levels(),
            array_size: file.array_size(),
        };
        let two_channel = format.starts_with("BC5") || format.starts_with("R8G8_") || format.starts_with("R16G16_");
        let plain_2d = !file.is_cube() && !file.is_volume() && file.array_size() == 1;
        let srgb = file.is_srgb();
        let dds = plain_2d.then_some(file);
        return Ok(TextureFile { levels, srgb, description, two_channel, dds, name: name.to_owned() });
    }
    let format = image::guess_format(&bytes).map_err(|_| FileError::NotAnImage { name: name.to_owned() })?;
    let reader = image::ImageReader::with_format(std::io::Cursor::new(&bytes), format);
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_IMAGE_SIDE);
    limits.max_image_height = Some(MAX_IMAGE_SIDE);
    let mut reader = reader;
    reader.limits(limits);
    let decoded =
        reader.decode().map_err(|e| FileError::NotDecoded { name: name.to_owned(), detail: e.to_string() })?.to_rgba8();
    let (width, height) = decoded.dimensions();
    let image = RgbaImage::from_pixels(width, height, decoded.into_raw())?;
    // On the web a JPEG arrives as the PNG the browser decoded it to (texel_ui::files::web).
    let lower = name.to_ascii_lowercase();
    let jpeg_name = lower.ends_with(".jpg") || lower.ends_with(".jpeg");
    let kind = if format == image::ImageFormat::Png && jpeg_name { "JPEG".to_owned() } else { format!("{format:?}") };
    Ok(TextureFile {
        levels: vec![image],
        srgb: true,
        description: FileFacts::Image { kind, width, height },
        two_channel: false,
        dds: None,
        name: name.to_owned(),
    })
}

impl TextureFile {
    /// A colour map: the file's own mips if it has a full chain, else a
    /// chain filtered in linear light.
    /// Returns the texture and how it was uploaded.
    pub fn upload_colour(self, gpu: &GpuContext, label: &str) -> Result<(SampledTexture, UploadFacts), RenderError> {
        if let Some(dds) = &self.dds {
            let uploaded = crate::dds_upload::upload_dds(gpu, label, dds)?;
            let mut texture = SampledTexture::from_view(uploaded.view(), &uploaded.texture, label);
            texture.source_format = Some(uploaded.source_format.clone());
            let upload = UploadFacts::Dds { source_format: uploaded.source_format.clone(), path: uploaded.path };
            return Ok((texture, upload));
        }
        let space = if self.srgb { ColorSpace::Srgb } else { ColorSpace::Linear };
        let base = self.levels.first().ok_or_else(|| no_image(&self.name))?;
        let full = texel_core::mip::full_mip_count(base.width, base.height) as usize;
        let srgb = self.srgb;
        let chain = if self.levels.len() == full {
            MipChain { levels: self.levels }
        } else {
            let mut levels = self.levels;
            MipChain::generate(levels.swap_remove(0), space)?
        };
        check_side(gpu, &chain)?;
        let texture = crate::texture::upload_mip_chain(gpu, label, &chain, space)?;
        Ok((texture, UploadFacts::Chain { levels: chain.levels.len(), srgb }))
    }
}

fn check_side(gpu: &GpuContext, chain: &MipChain) -> Result<(), RenderError> {
    let base = chain.base();
    let max = gpu.caps.max_texture_side;
    if base.width > max || base.height > max {
        return Err(RenderError::TargetTooLarge { width: base.width, height: base.height, max });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_map_names_are_recognised() {
        for name in ["bricks_n.png", "BricksNormal.dds", "tile_nrm.png", "stone-n.jpg", "rock_nm.png"] {
            assert!(looks_like_normal_map(name), "{name}");
        }
        for name in ["bricks.png", "snow.dds", "crate.png"] {
            assert!(!looks_like_normal_map(name), "{name}");
        }
    }

    #[test]
    fn bad_files_are_refused_with_their_name() {
        use texel_core::lecture::catalogue::{EN, KO};
        let refusal = |name: &str, bytes: &[u8]| decode(name, bytes.to_vec()).err().expect("refused");
        let notes = refusal("notes.txt", b"hello");
        assert_eq!(notes.to_string(), "notes.txt is not a PNG, JPEG or DDS file");
        assert_eq!(notes.message(&KO), "notes.txt 파일은 PNG, JPEG, DDS 파일이 아닙니다");
        let empty = refusal("empty.dds", b"DDS ");
        assert!(empty.message(&EN).starts_with("empty.dds could not be opened: the file is too short"), "{empty}");
        assert!(empty.message(&KO).starts_with("empty.dds 파일을 열 수 없습니다: "), "{}", empty.message(&KO));
        let png = refusal("broken.png", b"\x89PNG\r\n\x1a\ngarbage");
        assert!(png.to_string().starts_with("broken.png could not be decoded: "), "{png}");
        assert!(png.message(&KO).starts_with("broken.png 파일을 디코딩할 수 없습니다: "), "{}", png.message(&KO));
    }

    /// Natively the app decodes a JPEG itself (on the web the browser does, `texel_ui::files::web`).
    #[test]
    fn a_jpeg_file_opens_as_its_colours() {
        let mut jpeg = Vec::new();
        let plain = image::RgbImage::from_pixel(32, 16, image::Rgb([200, 60, 40]));
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut jpeg, 95).encode_image(&plain).expect("encode a JPEG");
        assert_eq!(image_size(&jpeg), Some((32, 16)));
        let file = decode("photo.jpg", jpeg).expect("a JPEG opens");
        let [r, g, b, a] = file.levels[0].get(10, 8);
        assert!(r.abs_diff(200) <= 3 && g.abs_diff(60) <= 3 && b.abs_diff(40) <= 3 && a == 255, "{r} {g} {b} {a}");
        assert!(file.srgb, "a photograph's bytes are sRGB-encoded colour");
    }

    #[test]
    fn an_image_too_large_is_scaled_to_fit() {
        let mut png = Vec::new();
        let wide = image::RgbaImage::from_pixel(300, 120, image::Rgba([200, 100, 50, 255]));
        image::ImageEncoder::write_image(
            image::codecs::png::PngEncoder::new(&mut png),
            wide.as_raw(),
            300,
            120,
            image::ExtendedColorType::Rgba8,
        )
        .expect("encode");
        assert_eq!(image_size(&png), Some((300, 120)));
        assert_eq!(image_size(b"DDS rest"), None);
        let (name, scaled) = fit_within("wide.png", png, 100).expect("scaled");
        assert_eq!(name, "wide-100x40.png");
        let file = decode(&name, scaled).expect("a PNG again");
        let level = &file.levels[0];
        assert_eq!((level.width, level.height), (100, 40));
        assert_eq!(level.get(50, 20), [200, 100, 50, 255], "a plain colour stays itself");
    }
}
