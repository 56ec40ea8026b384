//! What opening a file did, as facts: what the file is ([`FileFacts`]), how
//! it went up ([`UploadFacts`]) and where the scene put it ([`Now`]). The
//! app words an [`Opened`] in its language ([`Opened::message`], from the
//! catalogue's `FileText`), as it words a refusal
//! ([`RenderError::message`]); `Display` is the English (the CLI's words).

use crate::dds_upload::{DdsUploadError, UploadPath, short_format_name};
use crate::error::{FileError, RenderError};
use texel_core::lecture::catalogue::{self, Catalogue};
use texel_core::words::file_text::FileText;
use texel_core::words::template::fill;

/// What a file is, as its header says.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FileFacts {
    /// A DDS file: its format (the DXGI name), size, mip levels and array size.
    Dds { format: String, width: u32, height: u32, depth: u32, mips: u32, array_size: u32 },
    /// A PNG or JPEG (`kind` "PNG", "JPEG") of this size.
    Image { kind: String, width: u32, height: u32 },
}

impl FileFacts {
    /// "DDS BC1_UNORM_SRGB 256 x 256, 9 mips" or "PNG 512 x 512", in the words of `text`.
    pub fn text(&self, text: &FileText) -> String {
        match self {
            FileFacts::Dds { format, width, height, mips, .. } => fill(text.dds_file, &[format, width, height, mips]),
            FileFacts::Image { kind, width, height } => fill(text.image_file, &[kind, width, height]),
        }
    }
}

/// How a colour map went up to the GPU.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum UploadFacts {
    /// A DDS file as its format says: the path a file of `source_format` took.
    Dds { source_format: String, path: UploadPath },
    /// A PNG's or JPEG's mip chain of `levels` in RGBA8 (as sRGB where `srgb`).
    Chain { levels: usize, srgb: bool },
    /// A PNG or JPEG as a lit material's diffuse map: RGBA8, UNORM as the
    /// book or _SRGB as the colour space says.
    AsColourSpace,
}

impl UploadFacts {
    /// How it went up, in the words of `words`.
    pub fn text(&self, words: &Catalogue) -> String {
        match self {
            UploadFacts::Dds { source_format, path } => path.describe_in(source_format, words.dds),
            UploadFacts::Chain { levels, srgb } => {
                let format = short_format_name(if *srgb {
                    wgpu::TextureFormat::Rgba8UnormSrgb
                } else {
                    wgpu::TextureFormat::Rgba8Unorm
                });
                fill(words.files.image_levels, &[levels, &format])
            }
            UploadFacts::AsColourSpace => words.files.image_as_colour_space.to_owned(),
        }
    }
}

/// A file the user opened: its name, what it is and, for a colour map, how it went up.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OpenedFile {
    pub name: String,
    pub facts: FileFacts,
    pub upload: Option<UploadFacts>,
}

/// Where a scene put a file: a template of [`FileText`] with `{0}` the file
/// (`|text| text.now_ground_plane`).
pub type Place = fn(&FileText) -> &'static str;

/// Where the file is now.
#[derive(Clone, Debug)]
pub enum Now {
    /// The diffuse map of the lit material of this name.
    Material(String),
    /// Where the scene says.
    Place(Place),
    /// The DDS viewer shows it.
    Viewer,
}

/// What opening a file did: the file and where it is now.
#[derive(Clone, Debug)]
pub struct Opened {
    pub file: OpenedFile,
    pub now: Now,
}

impl OpenedFile {
    /// "good.dds (DDS BC7_UNORM_SRGB 256 x 256, 9 mips; BC7_UNORM_SRGB
    /// uploaded natively)", in the words of `words`.
    pub fn text(&self, words: &Catalogue) -> String {
        let facts = self.facts.text(words.files);
        match &self.upload {
            Some(upload) => fill(words.files.file_uploaded, &[&self.name, &facts, &upload.text(words)]),
            None => fill(words.files.file, &[&self.name, &facts]),
        }
    }

    pub fn now(self, now: Now) -> Opened {
        Opened { file: self, now }
    }

    /// The file where the scene says (`|text| text.now_ground_plane`).
    pub fn placed(self, place: Place) -> Opened {
        self.now(Now::Place(place))
    }
}

impl Opened {
    /// The opened file's name.
    pub fn name(&self) -> &str {
        &self.file.name
    }

    /// What was done, in the words of `words` (the UI language's catalogue).
    pub fn message(&self, words: &Catalogue) -> String {
        let text = words.files;
        match &self.now {
            Now::Material(material) => fill(text.now_material, &[&self.file.text(words), material]),
            Now::Place(place) => fill(place(text), &[&self.file.text(words)]),
            Now::Viewer => match &self.file.facts {
                FileFacts::Dds { format, width, height, depth, mips, array_size } => {
                    fill(text.opened_in_viewer, &[&self.file.name, format, width, height, depth, mips, array_size])
                }
                FileFacts::Image { .. } => self.file.text(words),
            },
        }
    }
}

impl std::fmt::Display for Opened {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message(&catalogue::EN))
    }
}

impl From<DdsUploadError> for RenderError {
    fn from(error: DdsUploadError) -> Self {
        match error {
            DdsUploadError::TooLarge { width, height, depth, max } => {
                FileError::UploadTooLarge { width, height, depth, max }.into()
            }
            DdsUploadError::TooManyLayers { layers, max } => FileError::UploadTooManyLayers { layers, max }.into(),
            DdsUploadError::NoBlockLayout { format } => FileError::NoBlockLayout { format }.into(),
            DdsUploadError::Dds(error) => error.into(),
        }
    }
}

/// The English of [`RenderError::from`] a [`DdsUploadError`].
impl std::fmt::Display for DdsUploadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", RenderError::from(self.clone()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::lecture::catalogue::{EN, KO};

    fn good_dds() -> OpenedFile {
        OpenedFile {
            name: "good.dds".to_owned(),
            facts: FileFacts::Dds {
                format: "BC7_UNORM_SRGB".to_owned(),
                width: 256,
                height: 256,
                depth: 1,
                mips: 9,
                array_size: 1,
            },
            upload: Some(UploadFacts::Dds {
                source_format: "BC7_UNORM_SRGB".to_owned(),
                path: UploadPath::NativeBc { format: wgpu::TextureFormat::Bc7RgbaUnormSrgb },
            }),
        }
    }

    #[test]
    fn what_was_opened_reads_in_either_language() {
        let crate_box = good_dds().now(Now::Material("wood_crate".to_owned()));
        assert_eq!(
            crate_box.to_string(),
            "good.dds (DDS BC7_UNORM_SRGB 256 x 256, 9 mips; BC7_UNORM_SRGB uploaded natively) is now the \
             wood_crate material's diffuse map"
        );
        assert_eq!(
            crate_box.message(&KO),
            "good.dds (DDS BC7_UNORM_SRGB 256 x 256, 밉 9개; BC7_UNORM_SRGB: 저장된 그대로 업로드합니다): 이제 \
             wood_crate 재질의 디퓨즈 맵입니다"
        );
        let png = OpenedFile {
            name: "a.png".to_owned(),
            facts: FileFacts::Image { kind: "PNG".to_owned(), width: 64, height: 32 },
            upload: Some(UploadFacts::Chain { levels: 7, srgb: true }),
        };
        assert_eq!(
            png.clone().placed(|text| text.now_ground_plane).message(&EN),
            "a.png (PNG 64 x 32; 7 levels in RGBA8 sRGB) is now on the ground plane"
        );
        assert_eq!(
            png.placed(|text| text.now_triangle).message(&KO),
            "a.png (PNG 64 x 32; RGBA8 sRGB로 밉 수준 7개): 이제 삼각형에 입혔습니다"
        );
        let viewer = OpenedFile { upload: None, ..good_dds() }.now(Now::Viewer);
        assert_eq!(viewer.to_string(), "opened good.dds: BC7_UNORM_SRGB 256 x 256 x 1, 9 mips, 1 layer(s)");
        assert_eq!(viewer.name(), "good.dds");
    }

    #[test]
    fn upload_refusals_are_render_errors() {
        let error = DdsUploadError::TooManyLayers { layers: 4096, max: 2048 };
        assert_eq!(
            error.to_string(),
            "this texture has 4096 layers (array slices times cube faces), more than this device allows (2048)"
        );
        assert!(RenderError::from(error).message(&KO).contains("4096개"));
    }
}
