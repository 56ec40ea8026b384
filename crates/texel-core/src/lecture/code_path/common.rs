//! What every layout's code shares: the book's variable names, the format
//! the code can name (legacy files have none), the SRV description of each
//! dimension, the wgpu texture, the back buffer and texconv steps.

use super::sampler::indent_lines;
use super::{CodeStep, Demo, Language, Listing, Placement, SrvDimension, TextureFacts};
use crate::state::ColourSpace;
use crate::words::code_text::CodeText;
use std::fmt::Write as _;

/// `wood_crate.dds` -> `woodCrateTex` (the book's naming).
pub fn variable(name: &str) -> String {
    let stem = name.rsplit(['/', '\\']).next().unwrap_or(name);
    let stem = stem.split('.').next().unwrap_or(stem);
    let mut out = String::new();
    let mut upper = false;
    for c in stem.chars() {
        if c.is_ascii_alphanumeric() {
            if out.is_empty() && c.is_ascii_digit() {
                out.push('t');
            }
            out.push(if upper {
                c.to_ascii_uppercase()
            } else if out.is_empty() {
                c.to_ascii_lowercase()
            } else {
                c
            });
            upper = false;
        } else {
            upper = !out.is_empty();
        }
    }
    if out.is_empty() { "diffuseTex".to_owned() } else { format!("{out}Tex") }
}

/// The file name without folders and extension, safe in a command line and a path string.
pub(super) fn file_stem(name: &str) -> String {
    let stem = name.rsplit(['/', '\\']).next().unwrap_or(name);
    let stem = stem.split('.').next().unwrap_or(stem);
    let safe: String = stem.chars().filter(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-')).collect();
    if safe.is_empty() { "texture".to_owned() } else { safe }
}

/// A file format without a DXGI name, and what the book's tools make of it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LegacyFormat {
    /// The D3D9-style name the file's header gives: `A8L8`.
    pub file: String,
    /// What `CreateDDSTextureFromFile12` creates from it; `None` where it
    /// refuses the file (ERROR_NOT_SUPPORTED: it never converts texels).
    pub loader: Option<&'static str>,
    /// What texconv converts it to; `None` where texconv cannot read it either.
    pub texconv: Option<&'static str>,
}

/// Whether `name` (without `DXGI_FORMAT_`) is a `DXGI_FORMAT` identifier.
pub fn is_dxgi_name(name: &str) -> bool {
    (1..=255u32).any(|n| crate::dds::DxgiFormat(n).name() == name)
}

/// The legacy format behind a file format name, if it is one (`A8L8 (legacy)`,
/// or any name that is not a DXGI identifier). The loader's and texconv's
/// choices follow DDSTextureLoader12's `GetDXGIFormat` and DirectXTex's
/// legacy table: luminance becomes R8/R8G8/R16, formats that need their
/// texels expanded only texconv converts.
pub fn legacy_format(name: &str) -> Option<LegacyFormat> {
    let bare = name.trim_end_matches(" (legacy)").trim();
    if bare == name && is_dxgi_name(name) {
        return None;
    }
    let (loader, texconv): (Option<&'static str>, Option<&'static str>) = match bare {
        "L8" => (Some("R8_UNORM"), Some("R8_UNORM")),
        "A8L8" | "L8A8" => (Some("R8G8_UNORM"), Some("R8G8_UNORM")),
        "L16" => (Some("R16_UNORM"), Some("R16_UNORM")),
        "A4L4" | "X4R4G4B4" => (None, Some("B4G4R4A4_UNORM")),
        "X1R5G5B5" => (None, Some("B5G5R5A1_UNORM")),
        "R3G3B2" => (None, Some("B5G6R5_UNORM")),
        "A8R3G3B2" | "X8B8G8R8" | "R8G8B8" | "B8G8R8" | "R8G8B8_UNORM" | "B8G8R8_UNORM" | "P8" | "A8P8" => {
            (None, Some("R8G8B8A8_UNORM"))
        }
        "UYVY" => (None, Some("YUY2")),
        // A DXGI-like name the `dds` crate decodes without an exact DXGI twin
        // (an X channel where DXGI has A): texconv writes the DXGI format.
        other => (None, static_dxgi_name(other)),
    };
    Some(LegacyFormat { file: bare.to_owned(), loader, texconv })
}

/// `name` as a `&'static str` when it is a DXGI identifier.
fn static_dxgi_name(name: &str) -> Option<&'static str> {
    const KNOWN: [&str; 8] = [
        "B5G5R5A1_UNORM",
        "B4G4R4A4_UNORM",
        "B5G6R5_UNORM",
        "R8G8B8A8_UNORM",
        "B8G8R8A8_UNORM",
        "B8G8R8X8_UNORM",
        "R10G10B10A2_UNORM",
        "R16G16_UNORM",
    ];
    KNOWN.into_iter().find(|known| *known == name)
}

/// The DXGI format (without the prefix) the code can name for a file in
/// `format`: the format itself, the loader's for a legacy file it reads,
/// texconv's for one it does not, or RGBA8 for one only re-saving helps.
pub fn code_format(format: &str) -> (String, Option<LegacyFormat>) {
    match legacy_format(format) {
        None => (format.to_owned(), None),
        Some(legacy) => {
            let named = legacy.loader.or(legacy.texconv).unwrap_or("R8G8B8A8_UNORM").to_owned();
            (named, Some(legacy))
        }
    }
}

/// The comment above the load call for a legacy file: what the loader does with it.
pub(super) fn legacy_load_comment(t: &TextureFacts) -> String {
    let Some(legacy) = legacy_format(&t.dxgi_format) else { return String::new() };
    let stem = file_stem(&t.name);
    match (legacy.loader, legacy.texconv) {
        (Some(loader), _) => {
            let mut text = format!(
                "// {stem}.dds holds D3DFMT_{file}, which has no DXGI name: CreateDDSTextureFromFile12 creates it as DXGI_FORMAT_{loader}.\n",
                file = legacy.file
            );
            if let Some(reads) = luminance_reads(&legacy.file) {
                let _ = writeln!(
                    text,
                    "// The shader then reads {reads}: the luminance in red. For grey, convert the file with\n\
                     // texconv -xlum -f R8G8B8A8_UNORM, which expands it to (L, L, L, A)."
                );
            }
            text
        }
        (None, Some(texconv)) => format!(
            "// {stem}.dds holds D3DFMT_{file}, which has no DXGI name and CreateDDSTextureFromFile12 refuses\n\
             // (ERROR_NOT_SUPPORTED): convert it first (the texconv step: -f {texconv}) and load that file.\n",
            file = legacy.file
        ),
        (None, None) => format!(
            "// {stem}.dds holds {file}, which neither CreateDDSTextureFromFile12 nor texconv reads:\n\
             // save it again as R8G8B8A8_UNORM (the texconv step) and load that file.\n",
            file = legacy.file
        ),
    }
}

/// The `D3D12_SHADER_RESOURCE_VIEW_DESC` lines of `t`, the view of the
/// resource `resource` (a variable of the listing): the format, the
/// dimension, and the mip range, as the book writes them, from the
/// resource's own description (`GetDesc()`, the live value in a comment)
/// for a view of the whole resource; the state's numbers for a view of part
/// of the chain. Each line after `indent`.
pub(super) fn srv_lines(t: &TextureFacts, resource: &str, indent: &str) -> String {
    let m = t.dimension.union_member();
    let (format, _) = code_format(&t.dxgi_format);
    let mut text = format!("srvDesc.Format = {resource}->GetDesc().Format; // here DXGI_FORMAT_{format}\n");
    let _ = writeln!(text, "srvDesc.ViewDimension = {};", t.dimension.d3d12_name());
    let view = &t.view;
    let _ = writeln!(text, "srvDesc.{m}.MostDetailedMip = {};", view.most_detailed_mip);
    if view.is_whole() {
        let _ = writeln!(text, "srvDesc.{m}.MipLevels = {resource}->GetDesc().MipLevels; // here {}", t.mip_levels);
    } else {
        let levels = view.levels(t.mip_levels);
        let _ = writeln!(
            text,
            "srvDesc.{m}.MipLevels = {}; // levels {} to {} of the {} the resource has",
            view.mip_levels,
            levels.start,
            levels.end - 1,
            t.mip_levels
        );
    }
    match t.dimension {
        SrvDimension::Texture2DArray { array_size } => {
            let _ = writeln!(text, "srvDesc.{m}.FirstArraySlice = 0;");
            let _ =
                writeln!(text, "srvDesc.{m}.ArraySize = {resource}->GetDesc().DepthOrArraySize; // here {array_size}");
            let _ =
                writeln!(text, "srvDesc.{m}.PlaneSlice = 0; // the plane of a planar format; colour formats have one");
        }
        SrvDimension::TextureCubeArray { cubes } => {
            let _ = writeln!(text, "srvDesc.{m}.First2DArrayFace = 0;");
            let _ =
                writeln!(text, "srvDesc.{m}.NumCubes = {resource}->GetDesc().DepthOrArraySize / 6; // here {cubes}");
        }
        _ => {}
    }
    let _ = writeln!(text, "srvDesc.{m}.ResourceMinLODClamp = {:?}f;", view.resource_min_lod_clamp);
    indent_lines(&text, indent)
}

/// The wgpu texture and view that hold `t` here.
pub(super) fn wgpu_texture(t: &TextureFacts) -> String {
    let dimension = match t.dimension {
        SrvDimension::Texture1D => "D1",
        SrvDimension::Texture3D { .. } => "D3",
        _ => "D2",
    };
    let layers = t.dimension.layers();
    let levels = t.view.levels(t.mip_levels);
    let mut text = format!(
        "let texture = device.create_texture(&wgpu::TextureDescriptor {{\n\
         \x20   label: Some(\"{stem}\"),\n\
         \x20   size: wgpu::Extent3d {{ width: {w}, height: {h}, depth_or_array_layers: {layers} }},\n\
         \x20   mip_level_count: {m},\n\
         \x20   sample_count: 1,\n\
         \x20   dimension: wgpu::TextureDimension::{dimension},\n\
         \x20   format: wgpu::TextureFormat::{wf},\n\
         \x20   usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,\n\
         \x20   view_formats: &[],\n\
         }});\n\
         // then queue.write_texture(...) once per mip level and layer: there is no upload heap to manage.\n",
        stem = file_stem(&t.name),
        w = t.width,
        h = t.height,
        m = t.mip_levels,
        wf = t.wgpu_format,
    );
    let _ = write!(
        text,
        "let view = texture.create_view(&wgpu::TextureViewDescriptor {{\n\
         \x20   format: Some(wgpu::TextureFormat::{wf}),\n\
         \x20   dimension: Some(wgpu::TextureViewDimension::{view}),\n\
         \x20   base_mip_level: {first},             // MostDetailedMip\n\
         \x20   mip_level_count: Some({count}),     // MipLevels\n\
         \x20   ..Default::default()\n\
         }});\n",
        wf = t.wgpu_format,
        view = t.dimension.wgpu_view(),
        first = levels.start,
        count = levels.end - levels.start,
    );
    let clamp = t.view.min_lod_in_view();
    if clamp > 0.0 {
        let _ = writeln!(
            text,
            "// ResourceMinLODClamp has no wgpu field: the sampler's lod_min_clamp is raised to {clamp:?} instead\n\
             // (both are lower bounds of the same LOD)."
        );
    }
    text
}

/// The back buffer a lit scene renders to in its colour space: the book's
/// UNORM swap chain, or the same buffers viewed as `_SRGB` (a flip-model
/// swap chain refuses `_SRGB` buffer formats, so the render-target view carries it).
pub fn back_buffer_step(colour_space: ColourSpace, demo: Demo, text: &CodeText) -> CodeStep {
    let lines = |lines: &[&str]| lines.iter().map(|line| format!("{line}\n")).collect::<String>();
    let (d3d12, wgpu) = match colour_space {
        ColourSpace::Book => (
            Listing::new(Language::Cpp, demo).part(
                Placement::In { class: demo.class(), function: "BuildPSOs" },
                lines(&[
                    "// D3DApp.h already has the member DXGI_FORMAT mBackBufferFormat = DXGI_FORMAT_R8G8B8A8_UNORM:",
                    "// one format for the swap chain's buffers (CreateSwapChain) and every PSO's render target,",
                    "// without _SRGB, so the pixel shader's result is the stored byte and lighting runs on the",
                    "// texels' stored values. BuildPSOs gives it to the opaque PSO's one render target:",
                    "opaquePsoDesc.NumRenderTargets = 1;",
                    "opaquePsoDesc.RTVFormats[0] = mBackBufferFormat;",
                ]),
            ),
            lines(&[
                "// The scene target is always TextureFormat::Rgba8UnormSrgb (what the viewport, the CLI and",
                "// the tests read). As the book, lighting.wgsl's to_target writes srgb_to_linear(result),",
                "// whose sRGB encoding is the result itself: the byte the book's UNORM back buffer holds.",
            ]),
        ),
        ColourSpace::SrgbCorrect => (
            Listing::new(Language::Cpp, demo).part(
                Placement::In { class: "D3DApp", function: "OnResize" },
                lines(&[
                    "// A flip-model swap chain keeps its buffers UNORM (DXGI_FORMAT_R8G8B8A8_UNORM); the",
                    "// render-target views are _SRGB, so the output merger encodes the shader's linear result.",
                    "// This replaces the loop that creates the RTVs:",
                    "D3D12_RENDER_TARGET_VIEW_DESC rtvDesc = {};",
                    "rtvDesc.Format = DXGI_FORMAT_R8G8B8A8_UNORM_SRGB;",
                    "rtvDesc.ViewDimension = D3D12_RTV_DIMENSION_TEXTURE2D;",
                    "CD3DX12_CPU_DESCRIPTOR_HANDLE rtvHeapHandle(mRtvHeap->GetCPUDescriptorHandleForHeapStart());",
                    "for (UINT i = 0; i < SwapChainBufferCount; i++)",
                    "{",
                    "    ThrowIfFailed(mSwapChain->GetBuffer(i, IID_PPV_ARGS(&mSwapChainBuffer[i])));",
                    "    md3dDevice->CreateRenderTargetView(mSwapChainBuffer[i].Get(), &rtvDesc, rtvHeapHandle);",
                    "    rtvHeapHandle.Offset(1, mRtvDescriptorSize);",
                    "}",
                    "// And in BuildPSOs: opaquePsoDesc.RTVFormats[0] = DXGI_FORMAT_R8G8B8A8_UNORM_SRGB;",
                    "// the colour textures' SRVs use the _SRGB formats (texconv -srgb).",
                ]),
            ),
            lines(&[
                "// The scene target is TextureFormat::Rgba8UnormSrgb: the hardware encodes what",
                "// fs_main returns (to_target passes the linear result through).",
            ]),
        ),
    };
    CodeStep { id: "back-buffer", title: text.back_buffer, d3d12, wgpu }
}

/// The `texel dds encode --format` name nearest to a DXGI format.
fn encode_name(dxgi: &str) -> &'static str {
    match dxgi.split('_').next().unwrap_or("") {
        "BC1" => "bc1",
        "BC3" => "bc3",
        "BC5" => "bc5",
        "BC7" => "bc7",
        "B8G8R8A8" => "bgra8",
        _ => "rgba8",
    }
}

/// The images a cube map, an array or a volume is assembled from, in
/// texassemble's order (six faces +X, -X, +Y, -Y, +Z, -Z per cube), and the
/// texassemble command that takes them; `None` for a 1D or 2D texture.
pub fn assembled_from(dimension: SrvDimension) -> Option<(&'static str, Vec<String>)> {
    let faces = |cubes: u32| -> Vec<String> {
        (0..cubes)
            .flat_map(|cube| {
                let n = if cubes > 1 { cube.to_string() } else { String::new() };
                ["posx", "negx", "posy", "negy", "posz", "negz"].map(|face| format!("{face}{n}.png"))
            })
            .collect()
    };
    let numbered = |what: &str, count: u32| (0..count).map(|i| format!("{what}{i}.png")).collect::<Vec<_>>();
    match dimension {
        SrvDimension::TextureCube => Some(("cube", faces(1))),
        SrvDimension::TextureCubeArray { cubes } => Some(("cubearray", faces(cubes))),
        SrvDimension::Texture2DArray { array_size } => Some(("array", numbered("layer", array_size))),
        SrvDimension::Texture3D { depth } => Some(("volume", numbered("slice", depth))),
        SrvDimension::Texture1D | SrvDimension::Texture2D => None,
    }
}

/// What a shader reads from a legacy luminance file loaded without
/// expanding it (L8 as R8_UNORM, A8L8 as R8G8_UNORM, L16 as R16_UNORM):
/// the luminance in red, the alpha in green. `None` for other formats.
pub(super) fn luminance_reads(file: &str) -> Option<&'static str> {
    match file {
        "L8" | "L16" => Some("(L, 0, 0, 1)"),
        "A8L8" | "L8A8" => Some("(L, A, 0, 1)"),
        _ => None,
    }
}

/// How `t`'s file is made: texconv from a PNG (texassemble first for cube
/// maps, arrays and volumes), or the conversion of a legacy file; each flag
/// passed is explained on a `rem` line, and only those. The file texconv
/// writes is `Textures\<stem>.dds`, the one the load step loads: `-o` is a
/// folder and the output keeps the input's name.
pub(super) fn texconv_step(t: &TextureFacts, demo: Demo, text: &CodeText) -> CodeStep {
    let (format, legacy) = code_format(&t.dxgi_format);
    let full = crate::mip::full_mip_count(t.width, t.height);
    let mips = if t.mip_levels == full { "0".to_owned() } else { t.mip_levels.to_string() };
    let srgb = format.ends_with("_SRGB");
    // The scene's stand-in for a book texture is written under the book's file name, which LoadTextures loads.
    let book = super::book_files::stand_in_for(demo, &t.name);
    let stem = book.map_or_else(|| file_stem(&t.name), |b| b.file.to_owned());
    let mut lines = String::new();
    if let Some(book) = book {
        let _ = writeln!(
            lines,
            "rem The book ships Textures\\{stem}.dds; this writes the texture on screen under its name\n\
             rem (keep a copy of the book's file), so the book's LoadTextures ({}) loads it.",
            book.key
        );
    }
    let assembled = if legacy.is_none() { assembled_from(t.dimension) } else { None };
    let input = if let Some(legacy) = &legacy {
        let _ = writeln!(
            lines,
            "rem {stem}.dds holds {}, which has no DXGI name: texconv rewrites it as {format}.",
            legacy.file
        );
        format!("{stem}.dds")
    } else if let Some((kind, files)) = &assembled {
        // texassemble writes the file -o names; texconv then writes Textures\<that name>.
        let _ = writeln!(lines, "texassemble {kind} -w {} -h {} -o {stem}.dds {}", t.width, t.height, files.join(" "));
        let _ = writeln!(
            lines,
            "rem texassemble {kind}: one DDS file of the {} images, in this order (-o: the file it writes);",
            files.len()
        );
        format!("{stem}.dds")
    } else {
        format!("{stem}.png")
    };
    let resize = legacy.is_none() && matches!(t.dimension, SrvDimension::Texture2D);
    let size = if resize { format!(" -w {} -h {}", t.width, t.height) } else { String::new() };
    let _ = writeln!(
        lines,
        "texconv -f {format} -m {mips}{srgb_flag}{size} -o Textures {input}",
        srgb_flag = if srgb { " -srgb" } else { "" },
    );
    let levels = if mips == "0" { "the full mip chain".to_owned() } else { format!("{mips} mip level(s)") };
    let _ = writeln!(lines, "rem -f {format}: the DXGI format written; -m {mips}: {levels};");
    if srgb {
        let _ = writeln!(
            lines,
            "rem -srgb: -srgbi and -srgbo, the input and the output are sRGB (the _SRGB format stores sRGB bytes);"
        );
    }
    if resize {
        let _ = writeln!(lines, "rem -w {} -h {}: the size in texels;", t.width, t.height);
    }
    if let Some(reads) = legacy.as_ref().and_then(|l| luminance_reads(&l.file)) {
        let _ = writeln!(
            lines,
            "rem As {format} the shader reads {reads}; texconv -xlum -f R8G8B8A8_UNORM would expand the\n\
             rem luminance to grey instead (the view's format then R8G8B8A8_UNORM too);"
        );
    }
    let _ = writeln!(
        lines,
        "rem -o Textures: the folder it writes to (../../Textures in the book's projects), under the input's\n\
         rem name: Textures\\{stem}.dds, the file LoadTextures loads."
    );
    let inputs = match &assembled {
        Some((_, files)) => files.join(" "),
        None => format!("{stem}.png"),
    };
    let wgpu = match t.dimension {
        SrvDimension::Texture3D { .. } => {
            "# texel dds encode makes 2D textures, arrays and cube maps; a volume comes from the DDS viewer's samples or texconv.\n"
                .to_owned()
        }
        dimension => format!(
            "texel dds encode {inputs} --format {enc}{srgb_flag}{mips_flag}{cube_flag} --out {stem}.dds\n",
            enc = encode_name(&format),
            srgb_flag = if srgb { " --srgb" } else { "" },
            mips_flag = if t.mip_levels > 1 { " --mips" } else { "" },
            cube_flag = if matches!(dimension, SrvDimension::TextureCube | SrvDimension::TextureCubeArray { .. }) {
                " --cube"
            } else {
                ""
            },
        ),
    };
    CodeStep {
        id: "texconv",
        title: text.texconv,
        d3d12: Listing::new(Language::Command, Demo::Crate).part(Placement::File, lines),
        wgpu,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_become_the_books_variables() {
        assert_eq!(variable("wood_crate.dds"), "woodCrateTex");
        assert_eq!(variable("C:\\t\\3d-bricks.png"), "t3dBricksTex");
        assert_eq!(variable(""), "diffuseTex");
        assert_eq!(file_stem("my file\"x.dds"), "myfilex");
    }

    #[test]
    fn legacy_formats_say_what_the_loader_and_texconv_make() {
        assert_eq!(legacy_format("BC1_UNORM"), None);
        let a8l8 = legacy_format("A8L8 (legacy)").expect("legacy");
        assert_eq!((a8l8.file.as_str(), a8l8.loader, a8l8.texconv), ("A8L8", Some("R8G8_UNORM"), Some("R8G8_UNORM")));
        let a4l4 = legacy_format("A4L4 (legacy)").expect("legacy");
        assert_eq!((a4l4.loader, a4l4.texconv), (None, Some("B4G4R4A4_UNORM")));
        assert_eq!(code_format("A4L4 (legacy)").0, "B4G4R4A4_UNORM");
        assert_eq!(code_format("MASKED16 (legacy)").0, "R8G8B8A8_UNORM");
        assert_eq!(code_format("B8G8R8_UNORM (legacy)").0, "R8G8B8A8_UNORM");
        assert!(is_dxgi_name("BC7_UNORM_SRGB") && !is_dxgi_name("A8L8"));
    }
}
