//! The Korean words of the sampler and code panels that texel-core makes
//! (the [`SamplerText`] of [`super::catalogue::KO`]). D3D12, WebGPU and
//! WGSL identifiers and the `{n}` placeholders stay as in English; like the
//! English clauses, these end without a full stop, because the panels put
//! them after a colon or join them.

use super::sampler_text::SamplerText;

pub static KO: SamplerText = SamplerText {
    webgpu_supported: "WebGPU의 필터링 샘플러로 이 필터를 그대로 표현할 수 있습니다",
    webgpu_comparison_depth_only: "COMPARISON_ 필터는 각 탭을 기준값과 비교합니다(SampleCmp). WebGPU는 이 비교를 깊이 텍스처의 비교 샘플러에서만 제공하고, 색 샘플링에는 제공하지 않습니다",
    webgpu_no_min_max: "MINIMUM_/MAXIMUM_ 필터는 탭들의 최솟값/최댓값을 돌려줍니다(D3D12 타일드 리소스의 리덕션). WebGPU에는 리덕션 샘플러가 없으므로 WebGPU의 색 샘플링에는 적용되지 않습니다",
    anisotropy_off: "비등방성 필터링이 꺼져 있습니다(필터가 ANISOTROPIC이 아님)",
    anisotropy_active: "ANISOTROPIC은 풋프린트의 긴 축을 따라 탭을 최대 {0}개 취합니다. WebGPU에서는 anisotropyClamp {0}에 해당하며, WebGPU는 이 값을 쓸 때 축소, 확대, 밉 필터가 모두 선형일 것을 요구합니다",
    anisotropy_ignored: "MaxAnisotropy {0}: 아무 효과가 없습니다. D3D12는 MaxAnisotropy를 ANISOTROPIC 필터에서만 씁니다. {1}",
    anisotropy_ignored_all_linear: "축소, 확대, 밉이 모두 선형인 이 필터라면 WebGPU는 anisotropyClamp를 받아들이지만, D3D12는 MaxAnisotropy를 ANISOTROPIC에서만 적용하므로 WebGPU 샘플러에는 anisotropyClamp 1을 줍니다",
    anisotropy_ignored_not_linear: "게다가 WebGPU는 축소, 확대, 밉이 모두 선형이 아니면 anisotropyClamp > 1을 거부합니다",
    error_max_anisotropy: "MaxAnisotropy {0}: D3D12가 ANISOTROPIC 필터에 받아들이는 범위 1-16을 벗어납니다",
    error_not_a_number: "{0}: NaN입니다. D3D12에는 수가 필요합니다(MinLOD/MaxLOD에는 무한대도 허용됩니다)",
    error_infinite_bias: "MipLODBias {0}: 유한한 값이 아닙니다",
    instead_standard_filter: "단계가 같은 표준 필터로 샘플링합니다: {0}",
    instead_mirror_once: "셰이더가 CLAMP 샘플러로 |좌표|를 샘플링하고(0을 기준으로 한 번 뒤집은 다음 클램프), 좌표가 음수인 곳에서는 미분의 부호를 뒤집습니다",
    instead_manual_border: "셰이더가 직접 필터링합니다: uv 미분으로 LOD를 구하고, 모든 탭을 textureLoad로 읽으며, 텍스처 바깥의 탭은 테두리 색(선형 공간 값)을 읽은 것으로 보고 텍셀과 똑같이 가중치를 줍니다",
    instead_bias: "WebGPU 샘플러에는 LOD 바이어스가 없으므로 셰이더가 더합니다(textureSampleBias로, 또는 SampleLevel의 LOD에)",
    instead_inverted_lod: "WebGPU는 lodMinClamp > lodMaxClamp를 거부합니다. D3D12는 MinLOD > MaxLOD를 잘못된 값으로 보지만, 실행되는 곳에서는 제한 순서 때문에 MinLOD가 이기므로 두 범위 제한 값을 모두 MinLOD로 둡니다",
    note_native_border: "{0} = BORDER: wgpu의 네이티브 ClampToBorder를 씁니다(교차 검증용)",
    note_no_anisotropic_filtering: "이 장치는 비등방성 필터링을 지원하지 않으므로 여기서는 ANISOTROPIC이 삼선형으로 샘플링합니다",
    note_max_anisotropy_range: "MaxAnisotropy {0}: 1-16 범위를 벗어납니다. ANISOTROPIC 필터라면 D3D12가 거부합니다",
};
