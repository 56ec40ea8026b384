//! Sample DDS files of every kind the viewer shows, made by our own code:
//! a cube map whose faces are labelled (+X ... -Z), a texture array whose
//! layers are numbered, a volume whose slices are numbered, and a BC7 file.
//! `cargo xtask assets` writes them to `assets/textures/`; the web build
//! fetches one only when it is chosen, the desktop build makes it in memory.

use super::{DdsError, EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind, encode_dds, write_volume_dds};
use crate::image::RgbaImage;
use crate::words::dds_text::DdsText;

/// (file name, what it is in English), in the order the viewer offers
/// them; [`description`] says what each is in the UI's language.
pub const SAMPLES: [(&str, &str); 4] = [
    ("sample_cube.dds", "cube map, six labelled faces, BC1 sRGB, mips"),
    ("sample_array.dds", "texture array of 4 numbered layers, BC1 sRGB, mips"),
    ("sample_volume.dds", "volume texture, 64 x 64 x 8 numbered slices, RGBA8 sRGB"),
    ("sample_bricks_bc7.dds", "bricks, BC7 sRGB, mips"),
];

/// What sample `name` is, in the words of `text` (the UI language's
/// [`DdsText`]); `None` for a name that is not one of [`SAMPLES`].
pub fn description(name: &str, text: &DdsText) -> Option<&'static str> {
    match name {
        "sample_cube.dds" => Some(text.sample_cube),
        "sample_array.dds" => Some(text.sample_array),
        "sample_volume.dds" => Some(text.sample_volume),
        "sample_bricks_bc7.dds" => Some(text.sample_bricks_bc7),
        _ => None,
    }
}

/// 5 x 7 glyphs, one row per byte (bit 4 is the left column).
fn glyph(c: char) -> [u8; 7] {
    match c {
        '+' => [0x00, 0x04, 0x04, 0x1f, 0x04, 0x04, 0x00],
        '-' => [0x00, 0x00, 0x00, 0x1f, 0x00, 0x00, 0x00],
        'X' => [0x11, 0x11, 0x0a, 0x04, 0x0a, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x0a, 0x04, 0x04, 0x04, 0x04],
        'Z' => [0x1f, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1f],
        '0' => [0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e],
        '1' => [0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e],
        '2' => [0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f],
        '3' => [0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e],
        '4' => [0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02],
        '5' => [0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e],
        '6' => [0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e],
        '7' => [0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        _ => [0; 7],
    }
}

/// A `size` x `size` tile of `background` with `text` drawn large and centred in white.
pub fn labelled(size: u32, background: [u8; 3], text: &str) -> Result<RgbaImage, crate::image::ImageError> {
    let mut image = RgbaImage::new(size, size)?;
    let chars: Vec<char> = text.chars().collect();
    let columns = chars.len() as u32 * 6;
    let scale = (size * 3 / 4 / columns.max(1)).clamp(1, size / 9);
    let (x0, y0) = ((size - columns * scale) / 2, (size - 7 * scale) / 2);
    for y in 0..size {
        for x in 0..size {
            // A thin dark frame shows where each face or layer ends.
            let frame = x < 2 || y < 2 || x + 2 >= size || y + 2 >= size;
            let mut rgb = if frame { [20, 20, 20] } else { background };
            if x >= x0 && y >= y0 && !frame {
                let (gx, gy) = ((x - x0) / scale, (y - y0) / scale);
                let (index, column) = ((gx / 6) as usize, gx % 6);
                if let Some(&c) = chars.get(index)
                    && gy < 7
                    && column < 5
                    && glyph(c)[gy as usize] & (0x10 >> column) != 0
                {
                    rgb = [255, 255, 255];
                }
            }
            image.put(x, y, [rgb[0], rgb[1], rgb[2], 255]);
        }
    }
    Ok(image)
}

const COLOURS: [[u8; 3]; 8] = [
    [200, 40, 40],
    [40, 150, 60],
    [40, 80, 200],
    [200, 160, 30],
    [150, 50, 170],
    [30, 160, 170],
    [120, 120, 120],
    [220, 100, 40],
];

/// Making a sample's images failed (only where memory runs out).
fn made(err: crate::image::ImageError) -> DdsError {
    DdsError::encode(format!("the sample's images could not be made: {err}"))
}

/// The bytes of sample `name` (one of [`SAMPLES`]).
pub fn generate(name: &str) -> Result<Vec<u8>, DdsError> {
    let bc1 = |cube: bool| EncodeOptions {
        format: EncodeFormat::Bc1,
        srgb: true,
        mips: true,
        header: HeaderKind::Dx10,
        cube,
        quality: EncodeQuality::Normal,
    };
    match name {
        "sample_cube.dds" => {
            let faces = ["+X", "-X", "+Y", "-Y", "+Z", "-Z"]
                .iter()
                .zip(COLOURS)
                .map(|(label, colour)| labelled(128, colour, label))
                .collect::<Result<Vec<_>, _>>()
                .map_err(made)?;
            encode_dds(&faces, &bc1(true))
        }
        "sample_array.dds" => {
            let layers = (0..4)
                .map(|i| labelled(128, COLOURS[i], &i.to_string()))
                .collect::<Result<Vec<_>, _>>()
                .map_err(made)?;
            encode_dds(&layers, &bc1(false))
        }
        "sample_volume.dds" => {
            let slices = (0..8)
                .map(|i| labelled(64, COLOURS[i], &i.to_string()))
                .collect::<Result<Vec<_>, _>>()
                .map_err(made)?;
            write_volume_dds(&slices, true)
        }
        "sample_bricks_bc7.dds" => {
            let options = EncodeOptions { format: EncodeFormat::Bc7, ..bc1(false) };
            encode_dds(&[crate::procedural::bricks(256).map_err(made)?], &options)
        }
        other => Err(DdsError::encode(format!(
            "no sample file is called {other}; samples are: {}",
            SAMPLES.map(|(name, _)| name).join(", ")
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dds::{DdsFile, DdsLimits};

    #[test]
    fn every_sample_is_described_in_either_language() {
        use crate::words::dds_text::EN;
        use crate::words::dds_text_ko::KO;
        for (name, what) in SAMPLES {
            assert_eq!(description(name, &EN), Some(what), "the English words are the list's");
            let korean = description(name, &KO).unwrap_or_default();
            assert!(korean.chars().any(|c| ('\u{AC00}'..='\u{D7A3}').contains(&c)), "{name}: {korean}");
        }
        assert_eq!(description("nope.dds", &EN), None);
    }

    #[test]
    fn every_kind_reads_back() {
        let open = |name: &str| DdsFile::parse_owned(generate(name).expect(name), &DdsLimits::default()).expect(name);
        let cube = open("sample_cube.dds");
        assert!(cube.is_cube());
        assert_eq!((cube.faces(), cube.mip_levels()), (6, 8));
        let array = open("sample_array.dds");
        assert_eq!(array.array_size(), 4);
        let volume = open("sample_volume.dds");
        assert!(volume.is_volume());
        assert_eq!(volume.mip_size(0), (64, 64, 8));
        // Slice 3 is the fourth colour, with its digit in white at the centre.
        let slice = volume.decode(0, 0, 0, 3).expect("slice").to_rgba_image(0.0).expect("rgba");
        assert_eq!(slice.get(4, 4)[..3], COLOURS[3]);
        assert!((0..64).any(|x| slice.get(x, 32) == [255, 255, 255, 255]));
        assert_eq!(open("sample_bricks_bc7.dds").format_name(), "BC7_UNORM_SRGB");
        assert!(generate("nope.dds").is_err());
    }
}
