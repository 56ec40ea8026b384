//! The code panel's text: for a sampler description, the D3D12 C++ and HLSL
//! a student would write, and the wgpu Rust and WGSL that actually run here.

use crate::d3d12_sampler::{AddressMode, FilterMode, SamplerDesc};
use crate::lecture::code_path::{CodeFacts, Demo, Listing, SrvDimension, sampler};
use crate::sampler_plan::{NativeAddress, NativeBorder, SamplePath, SamplerPlan};
use crate::words::sampler_text::SamplerText;
use std::fmt::Write as _;

/// The four listings (code: their comments stay English, as the book's do;
/// the notes on what the web emulates are [`code_notes`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SamplerCode {
    pub d3d12_cpp: Listing,
    pub hlsl: Listing,
    pub wgpu_rust: String,
    pub wgsl: String,
}

fn rust_float(value: f32) -> String {
    format!("{value:?}")
}

fn wgpu_address(mode: NativeAddress) -> &'static str {
    match mode {
        NativeAddress::Repeat => "wgpu::AddressMode::Repeat",
        NativeAddress::MirrorRepeat => "wgpu::AddressMode::MirrorRepeat",
        NativeAddress::ClampToEdge => "wgpu::AddressMode::ClampToEdge",
        NativeAddress::ClampToBorder(_) => "wgpu::AddressMode::ClampToBorder",
    }
}

fn wgpu_filter(mode: FilterMode) -> &'static str {
    match mode {
        FilterMode::Point => "wgpu::FilterMode::Nearest",
        FilterMode::Linear => "wgpu::FilterMode::Linear",
    }
}

fn wgpu_rust(plan: &SamplerPlan) -> String {
    let n = &plan.native;
    let border = n.address.iter().find_map(|a| match a {
        NativeAddress::ClampToBorder(b) => Some(match b {
            NativeBorder::TransparentBlack => "Some(wgpu::SamplerBorderColor::TransparentBlack)",
            NativeBorder::OpaqueBlack => "Some(wgpu::SamplerBorderColor::OpaqueBlack)",
            NativeBorder::OpaqueWhite => "Some(wgpu::SamplerBorderColor::OpaqueWhite)",
        }),
        _ => None,
    });
    let mip = match n.mip {
        FilterMode::Point => "wgpu::MipmapFilterMode::Nearest",
        FilterMode::Linear => "wgpu::MipmapFilterMode::Linear",
    };
    let mut text = String::new();
    if plan.path == SamplePath::Manual {
        text.push_str("// BORDER runs on the shader's manual path (textureLoad), which never samples;\n// this sampler is bound but unused.\n");
    }
    let _ = write!(
        text,
        "let sampler = device.create_sampler(&wgpu::SamplerDescriptor {{\n    \
         label: Some(\"diffuse_sampler\"),\n    \
         address_mode_u: {},\n    \
         address_mode_v: {},\n    \
         address_mode_w: {},\n    \
         mag_filter: {},\n    \
         min_filter: {},\n    \
         mipmap_filter: {mip},\n    \
         lod_min_clamp: {},\n    \
         lod_max_clamp: {},\n    \
         compare: None,\n    \
         anisotropy_clamp: {},\n    \
         border_color: {},\n}});\n",
        wgpu_address(n.address[0]),
        wgpu_address(n.address[1]),
        wgpu_address(n.address[2]),
        wgpu_filter(n.mag),
        wgpu_filter(n.min),
        rust_float(n.lod_min_clamp()),
        rust_float(n.lod_max_clamp()),
        n.anisotropy_clamp,
        border.unwrap_or("None"),
    );
    text
}

/// The WGSL that samples the diffuse map here.
pub fn wgsl(desc: &SamplerDesc, plan: &SamplerPlan, dimension: SrvDimension, shown_layer: u32) -> String {
    let (kind, coordinate) = match dimension {
        SrvDimension::Texture1D => ("texture_1d<f32>", "pin.uv.x".to_owned()),
        SrvDimension::Texture2D => ("texture_2d<f32>", "pin.uv".to_owned()),
        SrvDimension::Texture2DArray { .. } => ("texture_2d_array<f32>", format!("pin.uv, {shown_layer}")),
        SrvDimension::TextureCube => ("texture_cube<f32>", "normalize(pin.normal)".to_owned()),
        SrvDimension::TextureCubeArray { .. } => {
            ("texture_cube_array<f32>", format!("normalize(pin.normal), {shown_layer}"))
        }
        SrvDimension::Texture3D { depth } => {
            ("texture_3d<f32>", format!("vec3(pin.uv, {:?})", (shown_layer as f32 + 0.5) / depth.max(1) as f32))
        }
    };
    if dimension != SrvDimension::Texture2D {
        // The emulations (manual path, mirror once, bias) are written for 2D textures; the view's own type samples here.
        return format!(
            "@group(2) @binding(0) var diffuse_map: {kind}; // the view's dimension: {}\n\
             @group(2) @binding(1) var diffuse_sampler: sampler;\n\n\
             // In fs_main:\n\
             let diffuse_albedo = textureSample(diffuse_map, diffuse_sampler, {coordinate}) * material.diffuse_albedo;\n",
            dimension.wgpu_view()
        );
    }
    let declarations = "@group(2) @binding(0) var diffuse_map: texture_2d<f32>;\n\
                        @group(2) @binding(1) var diffuse_sampler: sampler;\n\
                        @group(2) @binding(2) var<uniform> sampling: SamplingParams; // see sampling.wgsl\n\n";
    let folds = [desc.address_u, desc.address_v].contains(&AddressMode::MirrorOnce);
    let call = match plan.path {
        SamplePath::Manual => "// d3d12_sample takes the manual path: LOD from dpdx/dpdy, mip levels,\n\
             // every tap addressed per D3D12 and read with textureLoad,\n\
             // out-of-range taps replaced by sampling.border_color.\n\
             let diffuse_albedo = d3d12_sample(pin.uv) * material.diffuse_albedo;\n"
            .to_owned(),
        SamplePath::Hardware if folds => {
            "// MIRROR_ONCE: |uv| through a ClampToEdge sampler, derivatives sign-flipped.\n\
             let s = select(vec2(1.0), select(vec2(1.0), vec2(-1.0), uv < vec2(0.0)), mirror_once_axes);\n\
             let scale = exp2(mip_lod_bias); // MipLODBias as a footprint scale\n\
             let diffuse_albedo = textureSampleGrad(diffuse_map, diffuse_sampler, uv * s,\n    \
             dpdx(uv) * s * scale, dpdy(uv) * s * scale) * material.diffuse_albedo;\n"
                .to_owned()
        }
        SamplePath::Hardware if desc.mip_lod_bias != 0.0 => format!(
            "// MipLODBias {}: WebGPU samplers have none, so the shader passes it.\n\
             let diffuse_albedo = textureSampleBias(diffuse_map, diffuse_sampler, pin.uv, {:?}) * material.diffuse_albedo;\n",
            desc.mip_lod_bias, desc.mip_lod_bias
        ),
        SamplePath::Hardware => {
            "let diffuse_albedo = textureSample(diffuse_map, diffuse_sampler, pin.uv) * material.diffuse_albedo;\n"
                .to_owned()
        }
    };
    format!("{declarations}// In fs_main:\n{call}")
}

/// The sampler tab: the sampler where a D3D12 program puts it, for the
/// demo and texture of `facts` (the Crate's 2D texture without them).
pub fn sampler_code(desc: &SamplerDesc, plan: &SamplerPlan, facts: Option<&CodeFacts>) -> SamplerCode {
    let demo = facts.map_or(Demo::Crate, |f| f.demo);
    let (dimension, layer) =
        facts.map_or((SrvDimension::Texture2D, 0), |f| (f.texture.dimension, f.texture.shown_layer));
    SamplerCode {
        d3d12_cpp: sampler::cpp_listing(demo, desc),
        hlsl: sampler::hlsl_listing(demo, dimension, layer, desc),
        wgpu_rust: wgpu_rust(plan),
        wgsl: wgsl(desc, plan, dimension, layer),
    }
}

/// The code panel's notes on what the web emulates (each emulation as
/// "feature: what runs instead", then the plan's notes), in the words of
/// `text` (the UI language's [`SamplerText`]; the CLI passes the English one).
/// Empty when the WebGPU sampler matches the D3D12 one.
pub fn code_notes(plan: &SamplerPlan, text: &SamplerText) -> Vec<String> {
    let emulations = plan.emulations.iter().map(|emulation| emulation.text(text));
    emulations.chain(plan.notes.iter().map(|note| note.text(text))).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::d3d12_sampler::{Filter, StaticSamplerPreset};
    use crate::sampler_plan::{BackendSupport, PlanOptions, plan};
    use crate::words::sampler_text::EN;
    use crate::words::sampler_text_ko::KO;

    const WEB: BackendSupport = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };

    #[test]
    fn a_static_sampler_is_shown_as_the_books_helper() {
        let s4 = StaticSamplerPreset::all()[4].desc;
        let code = sampler_code(&s4, &plan(&s4, WEB, PlanOptions::default()), None);
        let cpp = code.d3d12_cpp.text();
        assert!(cpp.contains("const CD3DX12_STATIC_SAMPLER_DESC anisotropicWrap("), "{cpp}");
        assert!(cpp.contains("    8); // maxAnisotropy"), "{cpp}");
        let hlsl = code.hlsl.text();
        assert!(hlsl.contains("SamplerState gsamAnisotropicWrap : register(s4);"), "{hlsl}");
        assert_eq!(hlsl.matches("gDiffuseMap : register(t0)").count(), 1, "{hlsl}");
        assert!(code.wgpu_rust.contains("anisotropy_clamp: 8,"), "{}", code.wgpu_rust);
        assert!(code.wgsl.contains("textureSample(diffuse_map, diffuse_sampler, pin.uv)"), "{}", code.wgsl);
        assert!(code_notes(&plan(&s4, WEB, PlanOptions::default()), &EN).is_empty());
        let s0 = StaticSamplerPreset::all()[0].desc;
        let code = sampler_code(&s0, &plan(&s0, WEB, PlanOptions::default()), None);
        assert!(code.d3d12_cpp.text().contains("D3D12_TEXTURE_ADDRESS_MODE_WRAP); // addressW"));
    }

    #[test]
    fn a_heap_sampler_fills_the_whole_desc_and_says_what_is_emulated() {
        let desc = SamplerDesc {
            filter: Filter::MinLinearMagMipPoint,
            address_u: AddressMode::Border,
            border_color: [0.25, 0.5, 0.75, 1.0],
            mip_lod_bias: 0.5,
            ..SamplerDesc::default()
        };
        let plan = plan(&desc, WEB, PlanOptions::default());
        let code = sampler_code(&desc, &plan, None);
        let cpp = code.d3d12_cpp.text();
        assert!(cpp.contains("samplerDesc.Filter = D3D12_FILTER_MIN_LINEAR_MAG_MIP_POINT;"));
        assert!(cpp.contains("samplerDesc.BorderColor[2] = 0.75f;"));
        assert!(cpp.contains("samplerDesc.MaxLOD = D3D12_FLOAT32_MAX;"));
        assert!(cpp.contains("CreateSampler(&samplerDesc, mSamplerHeap->GetCPUDescriptorHandleForHeapStart())"));
        assert!(code.hlsl.text().contains("gsamCustom : register(s6)"), "{}", code.hlsl.text());
        assert!(code.wgsl.contains("manual path"));
        let notes = code_notes(&plan, &EN);
        assert!(notes.iter().any(|n| n.starts_with("AddressU = BORDER")));
        assert!(notes.iter().any(|n| n.starts_with("MipLODBias = 0.5: WebGPU samplers have no LOD bias")));
        let korean = code_notes(&plan, &KO);
        assert_eq!(korean.len(), notes.len());
        assert!(korean.iter().any(|n| n.starts_with("MipLODBias = 0.5: WebGPU 샘플러에는 LOD 바이어스가 없으므로")));
    }

    #[test]
    fn bias_and_mirror_once_show_the_calls_that_run() {
        let bias = SamplerDesc { mip_lod_bias: -1.0, ..SamplerDesc::default() };
        assert!(
            sampler_code(&bias, &plan(&bias, WEB, PlanOptions::default()), None).wgsl.contains("textureSampleBias")
        );
        let once = SamplerDesc { address_v: AddressMode::MirrorOnce, ..SamplerDesc::default() };
        assert!(
            sampler_code(&once, &plan(&once, WEB, PlanOptions::default()), None).wgsl.contains("textureSampleGrad")
        );
    }
}
