//! The code panel's text: for a sampler description, the D3D12 C++ and HLSL
//! a student would write, and the wgpu Rust and WGSL that actually run here.

use crate::d3d12_sampler::{AddressMode, FilterMode, MAX_MAX_ANISOTROPY, SamplerDesc, StaticSamplerPreset};
use crate::lecture::sampler_text::SamplerText;
use crate::sampler_plan::{NativeAddress, NativeBorder, SamplePath, SamplerPlan};
use std::fmt::Write as _;

/// The four listings (code: their comments stay English, as the book's do;
/// the notes on what the web emulates are [`code_notes`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SamplerCode {
    pub d3d12_cpp: String,
    pub hlsl: String,
    pub wgpu_rust: String,
    pub wgsl: String,
}

/// `1.0f`, `-0.5f`, `D3D12_FLOAT32_MAX`.
fn cpp_float(value: f32) -> String {
    if value >= f32::MAX {
        "D3D12_FLOAT32_MAX".to_owned()
    } else if value <= -f32::MAX {
        "-D3D12_FLOAT32_MAX".to_owned()
    } else {
        format!("{value:?}f")
    }
}

fn rust_float(value: f32) -> String {
    format!("{value:?}")
}

/// The book's sampler variable names: `gsamPointWrap` for s0 ... `gsamAnisotropicClamp`.
fn hlsl_name(preset: Option<StaticSamplerPreset>) -> (String, u32) {
    match preset {
        Some(p) => {
            let mut chars = p.name.chars();
            let capitalised =
                chars.next().map(|c| c.to_ascii_uppercase().to_string() + chars.as_str()).unwrap_or_default();
            (format!("gsam{capitalised}"), p.register)
        }
        None => ("gsamCustom".to_owned(), 0),
    }
}

fn d3d12_cpp(desc: &SamplerDesc, preset: Option<StaticSamplerPreset>) -> String {
    if let Some(preset) = preset {
        let mut text = format!(
            "// One of the book's six static samplers (GetStaticSamplers):\nconst CD3DX12_STATIC_SAMPLER_DESC {}(\n    {}, // shaderRegister\n    {}, // filter\n    {}, // addressU\n    {}, // addressV\n    {}",
            preset.name,
            preset.register,
            desc.filter.d3d12_name(),
            desc.address_u.d3d12_name(),
            desc.address_v.d3d12_name(),
            desc.address_w.d3d12_name(),
        );
        if desc.max_anisotropy == MAX_MAX_ANISOTROPY {
            text.push_str("); // addressW\n");
        } else {
            let _ = write!(
                text,
                ", // addressW\n    {}, // mipLODBias\n    {}); // maxAnisotropy\n",
                cpp_float(desc.mip_lod_bias),
                desc.max_anisotropy
            );
        }
        text.push_str("// ... passed in the root signature's static sampler array.\n");
        return text;
    }
    let c = desc.border_color;
    format!(
        "D3D12_SAMPLER_DESC samplerDesc = {{}};\n\
         samplerDesc.Filter = {};\n\
         samplerDesc.AddressU = {};\n\
         samplerDesc.AddressV = {};\n\
         samplerDesc.AddressW = {};\n\
         samplerDesc.MipLODBias = {};\n\
         samplerDesc.MaxAnisotropy = {};\n\
         samplerDesc.ComparisonFunc = D3D12_COMPARISON_FUNC_ALWAYS;\n\
         samplerDesc.BorderColor[0] = {};\n\
         samplerDesc.BorderColor[1] = {};\n\
         samplerDesc.BorderColor[2] = {};\n\
         samplerDesc.BorderColor[3] = {};\n\
         samplerDesc.MinLOD = {};\n\
         samplerDesc.MaxLOD = {};\n\
         // A sampler heap (D3D12_DESCRIPTOR_HEAP_TYPE_SAMPLER, shader visible) holds it:\n\
         md3dDevice->CreateSampler(&samplerDesc, mSamplerHeap->GetCPUDescriptorHandleForHeapStart());\n",
        desc.filter.d3d12_name(),
        desc.address_u.d3d12_name(),
        desc.address_v.d3d12_name(),
        desc.address_w.d3d12_name(),
        cpp_float(desc.mip_lod_bias),
        desc.max_anisotropy,
        cpp_float(c[0]),
        cpp_float(c[1]),
        cpp_float(c[2]),
        cpp_float(c[3]),
        cpp_float(desc.min_lod),
        cpp_float(desc.max_lod),
    )
}

fn hlsl(preset: Option<StaticSamplerPreset>) -> String {
    let (name, register) = hlsl_name(preset);
    format!(
        "Texture2D    gDiffuseMap : register(t0);\n\
         SamplerState {name} : register(s{register});\n\n\
         // In the pixel shader:\n\
         float4 diffuseAlbedo = gDiffuseMap.Sample({name}, pin.TexC) * gDiffuseAlbedo;\n"
    )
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

fn wgsl(desc: &SamplerDesc, plan: &SamplerPlan) -> String {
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

pub fn sampler_code(desc: &SamplerDesc, plan: &SamplerPlan) -> SamplerCode {
    let preset = StaticSamplerPreset::matching(desc);
    SamplerCode {
        d3d12_cpp: d3d12_cpp(desc, preset),
        hlsl: hlsl(preset),
        wgpu_rust: wgpu_rust(plan),
        wgsl: wgsl(desc, plan),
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
    use crate::d3d12_sampler::Filter;
    use crate::lecture::sampler_text::{EN, KO};
    use crate::sampler_plan::{BackendSupport, PlanOptions, plan};

    const WEB: BackendSupport = BackendSupport { clamp_to_border: false, anisotropic_filtering: true };

    #[test]
    fn a_static_sampler_is_shown_as_the_books_helper() {
        let s4 = StaticSamplerPreset::all()[4].desc;
        let code = sampler_code(&s4, &plan(&s4, WEB, PlanOptions::default()));
        assert!(code.d3d12_cpp.contains("CD3DX12_STATIC_SAMPLER_DESC anisotropicWrap("), "{}", code.d3d12_cpp);
        assert!(code.d3d12_cpp.contains("    8); // maxAnisotropy"), "{}", code.d3d12_cpp);
        assert!(code.hlsl.contains("SamplerState gsamAnisotropicWrap : register(s4);"), "{}", code.hlsl);
        assert!(code.wgpu_rust.contains("anisotropy_clamp: 8,"), "{}", code.wgpu_rust);
        assert!(code.wgsl.contains("textureSample(diffuse_map, diffuse_sampler, pin.uv)"), "{}", code.wgsl);
        assert!(code_notes(&plan(&s4, WEB, PlanOptions::default()), &EN).is_empty());
        let s0 = StaticSamplerPreset::all()[0].desc;
        let code = sampler_code(&s0, &plan(&s0, WEB, PlanOptions::default()));
        assert!(code.d3d12_cpp.contains("D3D12_TEXTURE_ADDRESS_MODE_WRAP); // addressW"), "{}", code.d3d12_cpp);
    }

    #[test]
    fn a_custom_sampler_fills_the_whole_desc_and_says_what_is_emulated() {
        let desc = SamplerDesc {
            filter: Filter::MinLinearMagMipPoint,
            address_u: AddressMode::Border,
            border_color: [0.25, 0.5, 0.75, 1.0],
            mip_lod_bias: 0.5,
            ..SamplerDesc::default()
        };
        let plan = plan(&desc, WEB, PlanOptions::default());
        let code = sampler_code(&desc, &plan);
        assert!(code.d3d12_cpp.contains("samplerDesc.Filter = D3D12_FILTER_MIN_LINEAR_MAG_MIP_POINT;"));
        assert!(code.d3d12_cpp.contains("samplerDesc.BorderColor[2] = 0.75f;"));
        assert!(code.d3d12_cpp.contains("samplerDesc.MaxLOD = D3D12_FLOAT32_MAX;"));
        assert!(code.hlsl.contains("gsamCustom : register(s0)"));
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
        assert!(sampler_code(&bias, &plan(&bias, WEB, PlanOptions::default())).wgsl.contains("textureSampleBias"));
        let once = SamplerDesc { address_v: AddressMode::MirrorOnce, ..SamplerDesc::default() };
        assert!(sampler_code(&once, &plan(&once, WEB, PlanOptions::default())).wgsl.contains("textureSampleGrad"));
    }
}
