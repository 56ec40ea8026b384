//! The D3D12 resource path of the lecture, step by step, filled with the
//! live values of what is on screen: loading the DDS, the SRV heap and the
//! SRV, the root signature with the static samplers, the back buffer, the
//! draw, the HLSL, and the texconv line that makes such a file. Beside each
//! step, the wgpu Rust / WGSL that does the same here.
//!
//! The C++ and HLSL are the book's project's own: its class and member
//! names, d3dx12.h helpers and `ThrowIfFailed`, written as whole functions
//! or as lines with the place they go (a [`Placement`]), so that a student
//! can paste them into the Crate, TexColumns, TexWaves or NormalMap demo.
//! The test suite compiles every listing in that place (docs/ARCHITECTURE.md,
//! "The code a student pastes"); [`check`] checks what a compiler cannot.
//!
//! - `sampler`: where the sampler goes (the book's six, a seventh static
//!   sampler, a sampler heap) and its C++ and HLSL.
//! - `chapter9`: the Crate / TexColumns / TexWaves layout (Default.hlsl of chapter 9).
//! - `normal_map`: the NormalMap demo's layout (chapter 19).
//! - `common`: names, formats (legacy ones too), the SRV dimension's C++,
//!   the back buffer and texconv steps.

mod book_files;
mod chapter9;
pub mod check;
mod common;
mod input_layout;
pub mod normal_map;
mod render_target;
pub mod sampler;
pub mod sampler_code;

use crate::d3d12_sampler::SamplerDesc;
use crate::sampler_plan::SamplerPlan;
use crate::state::ColourSpace;
use crate::words::code_text::CodeText;
use std::fmt::Write as _;

pub use book_files::{BookTexture, book_textures, stand_in_for};
pub use common::{LegacyFormat, assembled_from, back_buffer_step, code_format, legacy_format, variable};
pub use input_layout::{TEXC_OFFSET, VERTEX_SIZE, texcoord_input_layout};
pub use render_target::OFFSCREEN_SLOT;

/// The book's demo a listing goes into (its app class and shaders).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Demo {
    /// Chapter 9's Crate (CrateApp): also the home of the sampler-lab
    /// scenes' code, which are not demos of the book.
    Crate,
    /// Chapter 9's TexColumns (TexColumnsApp): the Shapes scene.
    TexColumns,
    /// Chapter 9's TexWaves (TexWavesApp): the Hills and Waves scene.
    TexWaves,
    /// Chapter 19's NormalMap (NormalMapApp).
    NormalMap,
}

impl Demo {
    pub const ALL: [Demo; 4] = [Demo::Crate, Demo::TexColumns, Demo::TexWaves, Demo::NormalMap];

    /// The app class: `CrateApp`.
    pub fn class(self) -> &'static str {
        match self {
            Self::Crate => "CrateApp",
            Self::TexColumns => "TexColumnsApp",
            Self::TexWaves => "TexWavesApp",
            Self::NormalMap => "NormalMapApp",
        }
    }

    /// The render items the demo draws opaque, as its `Draw` names them.
    fn opaque_items(self) -> &'static str {
        match self {
            Self::Crate | Self::TexColumns => "mOpaqueRitems",
            Self::TexWaves | Self::NormalMap => "mRitemLayer[(int)RenderLayer::Opaque]",
        }
    }
}

/// The kind of texture an SRV views (`D3D12_SRV_DIMENSION`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SrvDimension {
    Texture1D,
    #[default]
    Texture2D,
    Texture2DArray {
        array_size: u32,
    },
    TextureCube,
    TextureCubeArray {
        cubes: u32,
    },
    Texture3D {
        depth: u32,
    },
}

impl SrvDimension {
    /// `D3D12_SRV_DIMENSION_TEXTURE2DARRAY`.
    pub fn d3d12_name(self) -> &'static str {
        match self {
            Self::Texture1D => "D3D12_SRV_DIMENSION_TEXTURE1D",
            Self::Texture2D => "D3D12_SRV_DIMENSION_TEXTURE2D",
            Self::Texture2DArray { .. } => "D3D12_SRV_DIMENSION_TEXTURE2DARRAY",
            Self::TextureCube => "D3D12_SRV_DIMENSION_TEXTURECUBE",
            Self::TextureCubeArray { .. } => "D3D12_SRV_DIMENSION_TEXTURECUBEARRAY",
            Self::Texture3D { .. } => "D3D12_SRV_DIMENSION_TEXTURE3D",
        }
    }

    /// The `D3D12_SHADER_RESOURCE_VIEW_DESC` union member: `Texture2DArray`.
    pub fn union_member(self) -> &'static str {
        self.hlsl_type()
    }

    /// The HLSL object type: `TextureCube`.
    pub fn hlsl_type(self) -> &'static str {
        match self {
            Self::Texture1D => "Texture1D",
            Self::Texture2D => "Texture2D",
            Self::Texture2DArray { .. } => "Texture2DArray",
            Self::TextureCube => "TextureCube",
            Self::TextureCubeArray { .. } => "TextureCubeArray",
            Self::Texture3D { .. } => "Texture3D",
        }
    }

    /// The wgpu view dimension: `D2Array`.
    pub fn wgpu_view(self) -> &'static str {
        match self {
            Self::Texture1D => "D1",
            Self::Texture2D => "D2",
            Self::Texture2DArray { .. } => "D2Array",
            Self::TextureCube => "Cube",
            Self::TextureCubeArray { .. } => "CubeArray",
            Self::Texture3D { .. } => "D3",
        }
    }

    /// `depth_or_array_layers` of the wgpu texture (6 per cube).
    pub fn layers(self) -> u32 {
        match self {
            Self::Texture1D | Self::Texture2D => 1,
            Self::Texture2DArray { array_size } => array_size,
            Self::TextureCube => 6,
            Self::TextureCubeArray { cubes } => 6 * cubes,
            Self::Texture3D { depth } => depth,
        }
    }
}

/// What the code needs to know of one texture.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureFacts {
    /// The texture's name (a file's name, or the generated texture's): `wood_crate`.
    pub name: String,
    /// The file's format without `DXGI_FORMAT_`: `BC1_UNORM_SRGB`; a legacy
    /// format without a DXGI name is `A8L8 (legacy)` ([`code_format`] says
    /// what the loader or texconv makes of it).
    pub dxgi_format: String,
    /// The wgpu format that holds it here: `Bc1RgbaUnormSrgb`.
    pub wgpu_format: String,
    pub width: u32,
    pub height: u32,
    pub mip_levels: u32,
    /// The texture's slot in the SRV heap, and how many SRVs the heap has.
    pub heap_index: u32,
    pub heap_size: u32,
    pub dimension: SrvDimension,
    /// The array slice, cube or depth slice on screen (0 for a plain 2D texture).
    pub shown_layer: u32,
    /// The view's mip range and clamp (`D3D12_TEX2D_SRV`); the book's is the whole chain.
    pub view: crate::srv_view::SrvView,
}

/// The normal-map scene's resources in the book's NormalMap layout: the 2D
/// textures in heap order (a diffuse and a normal map per material), the
/// sky's cube map after them, the material on screen and the shader's options.
#[derive(Clone, Debug, PartialEq)]
pub struct NormalMapFacts {
    /// Every 2D texture, in heap order (`heap_index` 0, 1, ...), with the book's names (`bricksDiffuseMap`).
    pub textures: Vec<TextureFacts>,
    pub sky: TextureFacts,
    /// The materials: name, diffuse and normal map heap indices.
    pub materials: Vec<NormalMapMaterial>,
    /// The material whose textures are on screen (an index into `materials`).
    pub shown: usize,
    pub shader: NormalMapShader,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NormalMapMaterial {
    pub name: String,
    pub diffuse: u32,
    pub normal: u32,
}

/// The options of the normal-map shader on screen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalMapShader {
    pub enabled: bool,
    pub strength: f32,
    pub flip_green: bool,
    pub two_channel: bool,
    pub reflections: bool,
}

impl Default for NormalMapShader {
    /// The book's: on, strength 1, DirectX green, three channels, reflections.
    fn default() -> Self {
        Self { enabled: true, strength: 1.0, flip_green: false, two_channel: false, reflections: true }
    }
}

/// Everything the code path shows, for the scene on screen.
#[derive(Clone, Debug, PartialEq)]
pub struct CodeFacts {
    pub demo: Demo,
    /// The texture on screen (the first material's, in a lit scene).
    pub texture: TextureFacts,
    /// The materials in SRV heap order (chapter 9: one texture each).
    pub materials: Vec<String>,
    /// The NormalMap layout, for the normal-map scene.
    pub normal_map: Option<NormalMapFacts>,
    /// Render to texture: the texture the first pass samples (loaded from
    /// its file, heap slot 0), where `texture` is the one drawn into (made
    /// with ALLOW_RENDER_TARGET, an RTV beside its SRV, not loaded).
    pub first_pass: Option<TextureFacts>,
}

impl CodeFacts {
    /// A texture shown through the Crate demo's code (the sampler-lab scenes, the DDS viewer).
    pub fn crate_demo(texture: TextureFacts) -> Self {
        Self { demo: Demo::Crate, texture, materials: Vec::new(), normal_map: None, first_pass: None }
    }
}

/// The language of a listing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    Cpp,
    Hlsl,
    /// A command line (texconv, texel).
    Command,
}

/// Where a part of a listing goes in the book's project.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Placement {
    /// Whole definitions at file scope: C++ functions, HLSL declarations and functions.
    File,
    /// Members of a class's declaration (C++).
    Member { class: &'static str },
    /// Statements inside a member function (C++): `CrateApp::Draw`.
    In { class: &'static str, function: &'static str },
    /// Whole HLSL declarations and functions in one of the demo's shader
    /// files (`Default.hlsl`, or NormalMap's `Common.hlsl`), each in place of
    /// the book's item of the same name there; a new name is added beside them.
    ShaderFile { file: &'static str },
    /// Statements inside the pixel shader `PS` (HLSL).
    PixelShader,
    /// Statements inside the vertex shader `VS` (HLSL).
    VertexShader,
}

/// One piece of a listing and the place it goes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CodePart {
    pub placement: Placement,
    pub code: String,
}

/// Code in one language for one demo, in parts, each with its place.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Listing {
    pub language: Language,
    pub demo: Demo,
    pub parts: Vec<CodePart>,
}

impl Listing {
    pub fn new(language: Language, demo: Demo) -> Self {
        Self { language, demo, parts: Vec::new() }
    }

    /// Adds a part (nothing when `code` is empty).
    pub fn part(mut self, placement: Placement, code: impl Into<String>) -> Self {
        let code = code.into();
        if !code.is_empty() {
            self.parts.push(CodePart { placement, code });
        }
        self
    }

    /// What the panel shows and `texel code` prints: the parts in order, each
    /// not at file scope under a comment naming its place.
    pub fn text(&self) -> String {
        let comment = if self.language == Language::Command { "rem" } else { "//" };
        let mut text = String::new();
        for (index, part) in self.parts.iter().enumerate() {
            if index > 0 {
                text.push('\n');
            }
            match part.placement {
                Placement::File => {}
                Placement::Member { class } => {
                    let _ = writeln!(text, "{comment} In the declaration of class {class}:");
                }
                Placement::In { class, function } => {
                    let _ = writeln!(text, "{comment} In {class}::{function}:");
                }
                Placement::ShaderFile { file } => {
                    let _ = writeln!(
                        text,
                        "{comment} In Shaders/{file}, each in place of the book's item of the same name:"
                    );
                }
                Placement::PixelShader => {
                    let _ = writeln!(text, "{comment} In the pixel shader (PS):");
                }
                Placement::VertexShader => {
                    let _ = writeln!(text, "{comment} In the vertex shader (VS):");
                }
            }
            text.push_str(&part.code);
            if !part.code.ends_with('\n') {
                text.push('\n');
            }
        }
        text
    }
}

/// One step: its title, the D3D12 code (C++, HLSL or a command line) and what runs here.
#[derive(Clone, Debug, PartialEq)]
pub struct CodeStep {
    pub id: &'static str,
    /// In the UI's language ([`CodeText`]); the code is the same in every language.
    pub title: &'static str,
    pub d3d12: Listing,
    pub wgpu: String,
}

/// What a step needs besides the facts.
pub(crate) struct StepInput<'a> {
    pub facts: &'a CodeFacts,
    pub sampler: &'a SamplerDesc,
    pub plan: &'a SamplerPlan,
    pub text: &'a CodeText,
}

/// Every step, in the lecture's order; a lit scene (`back_buffer` given)
/// adds its back buffer in its colour space. Titles in the words of `text`.
pub fn code_path(
    facts: &CodeFacts,
    sampler: &SamplerDesc,
    plan: &SamplerPlan,
    back_buffer: Option<ColourSpace>,
    text: &CodeText,
) -> Vec<CodeStep> {
    let input = StepInput { facts, sampler, plan, text };
    let mut steps = match &facts.normal_map {
        Some(normal_map) => normal_map::steps(&input, normal_map),
        None => chapter9::steps(&input),
    };
    if let Some(colour_space) = back_buffer {
        // After the root signature, as the lecture's order has it.
        let at = steps.iter().position(|s| s.id == "root-signature").map_or(steps.len(), |i| i + 1);
        steps.insert(at, back_buffer_step(colour_space, facts.demo, text));
    }
    // With render to texture the texture drawn into is no file: texconv makes the one the first pass samples.
    steps.push(common::texconv_step(facts.first_pass.as_ref().unwrap_or(&facts.texture), facts.demo, text));
    steps
}

/// The steps as one text (`texel code`), each under its title.
pub fn as_text(steps: &[CodeStep]) -> String {
    let mut text = String::new();
    for step in steps {
        let _ = write!(
            text,
            "// ===== {} =====\n// D3D12\n{}\n// wgpu / WGSL (what runs here)\n{}\n",
            step.title,
            step.d3d12.text(),
            step.wgpu
        );
    }
    text
}

#[cfg(test)]
mod tests;
