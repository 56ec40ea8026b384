//! The lecture's D3D12 code for a scene as it is: the one function the code
//! panel, `texel code` and the compile tests all call, so they show the same
//! text (docs/ARCHITECTURE.md, "The code a student pastes").

use crate::context::GpuContext;
use crate::scene::Scene;
use texel_core::d3d12_sampler::SamplerDesc;
use texel_core::lecture::code_path::sampler_code::{SamplerCode, sampler_code};
use texel_core::lecture::code_path::{CodeFacts, CodeStep, code_path};
use texel_core::sampler_plan::SamplerPlan;
use texel_core::state::ColourSpace;
use texel_core::words::code_text::CodeText;

/// Everything the code panel shows for a scene.
#[derive(Clone, Debug)]
pub struct SceneCode {
    pub facts: CodeFacts,
    /// The sampler the code builds: the state's, as the texture sees it
    /// (`code_path::sampler::seen_by`: AddressW does not count for a 2D texture).
    pub sampler: SamplerDesc,
    /// The state's own sampler.
    pub state_sampler: SamplerDesc,
    pub plan: SamplerPlan,
    /// The lit scenes' colour space (their back buffer step).
    pub back_buffer: Option<ColourSpace>,
    /// The sampler tab.
    pub sampler_code: SamplerCode,
    /// The resource path, step by step, titled in the words of the `CodeText` given.
    pub steps: Vec<CodeStep>,
}

/// The code of `scene` on `gpu`, of the state the scene holds (what it
/// shows follows the state first, drawn yet or not); `None` for a scene that
/// shows no texture.
pub fn scene_code(scene: &mut dyn Scene, gpu: &GpuContext, text: &CodeText) -> Option<SceneCode> {
    let code = scene.caps().code()?;
    code.follow_state(gpu);
    let facts = code.code_facts()?;
    let state_sampler =
        scene.state_mut().sampler_mut().map(|s| *s).unwrap_or_else(texel_core::state::book_default_sampler);
    let sampler = texel_core::lecture::code_path::sampler::seen_by(&state_sampler, facts.texture.dimension);
    let plan = crate::sampling::plan_for(&gpu.caps, &sampler);
    let back_buffer = scene.state().lit_view().map(|view| view.colour_space);
    let steps = code_path(&facts, &sampler, &plan, back_buffer, text);
    let sampler_code = sampler_code(&sampler, &plan, Some(&facts));
    Some(SceneCode { facts, sampler, state_sampler, plan, back_buffer, sampler_code, steps })
}

impl SceneCode {
    /// The sampler tab as `texel code` prints it: where the sampler goes and
    /// why (in the words of `text`), then its four listings.
    pub fn sampler_text(&self, title: &str, text: &CodeText) -> String {
        use texel_core::lecture::code_path::sampler::{binding_note, range_notes, w_note};
        let mut out = format!("// ===== {title} =====\n// {}\n", binding_note(&self.sampler, text));
        if let Some(note) = w_note(&self.state_sampler, &self.sampler, text) {
            out.push_str(&format!("// {note}\n"));
        }
        for note in range_notes(&self.sampler, text) {
            out.push_str(&format!("// {note}\n"));
        }
        let code = &self.sampler_code;
        out.push_str(&format!(
            "// D3D12 C++\n{}\n// HLSL\n{}\n// wgpu (Rust)\n{}\n// WGSL\n{}\n",
            code.d3d12_cpp.text(),
            code.hlsl.text(),
            code.wgpu_rust,
            code.wgsl
        ));
        out
    }
}
