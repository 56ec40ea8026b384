use texel_core::lecture::catalogue::Catalogue;
use texel_core::state::StateError;
use texel_core::words::file_text::FileText;
use texel_core::words::template::fill;

/// Everything the renderer can refuse, each with a message a student can act on.
///
/// What a user's file meets ([`RenderError::message`]) is worded in the UI
/// language's catalogue; `Display` is the English (the CLI's words).
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error(
        "no graphics adapter found{filter}. Available: {available}. \
         On Debian install a Vulkan driver (`apt-get install mesa-vulkan-drivers libvulkan1` gives the \
         lavapipe software adapter), or run `cargo xtask test`, which installs it"
    )]
    NoAdapter { filter: String, available: String },
    #[error("the graphics device could not be created: {0}")]
    RequestDevice(#[from] wgpu::RequestDeviceError),
    #[error("{}", target_too_large(.width, .height, .max))]
    TargetTooLarge { width: u32, height: u32, max: u32 },
    #[error("reading the image back from the GPU failed: {0}")]
    Readback(String),
    #[error("no scene is called `{name}`; scenes are: {known}")]
    UnknownScene { name: String, known: String },
    #[error(transparent)]
    State(#[from] StateError),
    #[error(transparent)]
    Image(#[from] texel_core::image::ImageError),
    #[error(transparent)]
    Dds(#[from] texel_core::dds::DdsError),
    /// A file the user opened, refused.
    #[error(transparent)]
    File(#[from] FileError),
    /// What the renderer's own files (the generated sky, the built-in
    /// textures) refused, in English.
    #[error("{0}")]
    FileNotAccepted(String),
    /// A shader made of a student's code that does not check.
    #[error("{0}")]
    Shader(String),
}

impl RenderError {
    /// The refusal in the words of `words` (the UI language's catalogue):
    /// a refused file, an image or a DDS file in that language; the rest
    /// (the device, the state, a student's shader) as `Display` words it.
    pub fn message(&self, words: &Catalogue) -> String {
        match self {
            RenderError::TargetTooLarge { width, height, max } => {
                fill(words.files.target_too_large, &[width, height, max])
            }
            RenderError::Image(error) => error.message(words.files),
            RenderError::Dds(error) => error.message(words.dds_errors),
            RenderError::File(error) => error.message(words),
            other => other.to_string(),
        }
    }
}

/// [`RenderError::TargetTooLarge`] in English.
fn target_too_large(width: &u32, height: &u32, max: &u32) -> String {
    fill(texel_core::words::file_text::EN.target_too_large, &[width, height, max])
}

/// Why a file the user opened was refused, as facts (its name, the reason)
/// that [`FileError::message`] words in a language.
#[derive(Debug)]
#[non_exhaustive]
pub enum FileError {
    /// Its first bytes are not a PNG's, a JPEG's or a DDS file's.
    NotAnImage {
        name: String,
    },
    /// The image decoder refused it: `detail` is the decoder's own words.
    NotDecoded {
        name: String,
        detail: String,
    },
    /// It decoded to no image.
    NoImage {
        name: String,
    },
    /// Scaling it down failed: `detail` is the encoder's own words.
    NotScaled {
        name: String,
        detail: String,
    },
    WrongByteCount {
        name: String,
    },
    /// The scene opens no files.
    NotHere {
        name: String,
    },
    /// The DDS reader refused it.
    NotOpened {
        name: String,
        error: texel_core::dds::DdsError,
    },
    /// It was opened but the picture of it could not be made.
    NotShown {
        name: String,
        why: Box<RenderError>,
    },
    /// Larger than the device's textures: `depth` is " x 16" for a volume.
    UploadTooLarge {
        width: u32,
        height: u32,
        depth: String,
        max: u32,
    },
    UploadTooManyLayers {
        layers: u32,
        max: u32,
    },
    /// A format without a block layout to upload (bi-planar video).
    NoBlockLayout {
        format: String,
    },
}

impl FileError {
    /// The refusal in the words of `words` (the UI language's catalogue).
    pub fn message(&self, words: &Catalogue) -> String {
        let text: &FileText = words.files;
        match self {
            FileError::NotAnImage { name } => fill(text.not_an_image, &[name]),
            FileError::NotDecoded { name, detail } => fill(text.not_decoded, &[name, detail]),
            FileError::NoImage { name } => fill(text.no_image, &[name]),
            FileError::NotScaled { name, detail } => fill(text.not_scaled, &[name, detail]),
            FileError::WrongByteCount { name } => fill(text.wrong_byte_count, &[name]),
            FileError::NotHere { name } => fill(text.not_here, &[name]),
            FileError::NotOpened { name, error } => fill(text.not_opened, &[name, &error.message(words.dds_errors)]),
            FileError::NotShown { name, why } => fill(text.not_shown, &[name, &why.message(words)]),
            FileError::UploadTooLarge { width, height, depth, max } => {
                fill(text.upload_too_large, &[width, height, depth, max])
            }
            FileError::UploadTooManyLayers { layers, max } => fill(text.upload_too_many_layers, &[layers, max]),
            FileError::NoBlockLayout { format } => fill(text.upload_no_block_layout, &[format]),
        }
    }
}

impl std::fmt::Display for FileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message(&texel_core::lecture::catalogue::EN))
    }
}

impl std::error::Error for FileError {}

#[cfg(test)]
mod tests {
    use super::*;
    use texel_core::lecture::catalogue::{EN, KO};

    #[test]
    fn refused_files_read_in_either_language() {
        let short = FileError::NotOpened {
            name: "broken.dds".to_owned(),
            error: texel_core::dds::DdsError::TruncatedHeader { len: 23 },
        };
        assert_eq!(
            short.to_string(),
            "broken.dds could not be opened: the file is too short to be a DDS file: it has 23 bytes, but the magic \
             'DDS ' and the header alone take 128"
        );
        let error = RenderError::from(short);
        assert!(error.message(&KO).starts_with("broken.dds 파일을 열 수 없습니다: DDS 파일이라기에는"));
        assert_eq!(error.message(&EN), error.to_string());
        let large = RenderError::TargetTooLarge { width: 20000, height: 10, max: 8192 };
        assert_eq!(large.to_string(), "a 20000 x 10 target is outside this device's limit of 8192 texels a side");
        assert!(large.message(&KO).contains("8192텍셀"));
        let not_here = RenderError::from(FileError::NotHere { name: "a.png".to_owned() });
        assert_eq!(not_here.to_string(), "this scene does not open files (not opening a.png); the DDS viewer does");
    }
}
