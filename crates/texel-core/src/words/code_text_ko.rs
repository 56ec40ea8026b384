//! [`super::code_text::CodeText`] in Korean. D3D12 identifiers stay as they are.

use super::code_text::CodeText;

pub static KO: CodeText = CodeText {
    load: "DDS 불러오기 (LoadTextures)",
    srv: "SRV 힙과 SRV (BuildDescriptorHeaps)",
    materials: "재질의 힙 인덱스 (BuildMaterials)",
    root_signature: "루트 서명과 정적 샘플러 (BuildRootSignature)",
    back_buffer: "후면 버퍼의 포맷",
    draw: "그릴 때의 바인딩 (Draw, DrawRenderItems)",
    shader: "셰이더에서 샘플링 (HLSL)",
    texconv: "DDS 만들기 (texconv)",
    render_target: "텍스처 하나, 뷰 둘: RTV와 SRV (텍스처에 렌더링, BuildDescriptorHeaps)",
    binding_book: "{0}: 교재의 정적 샘플러 여섯 개 중 하나이며, GetStaticSamplers가 루트 서명에 선언합니다.",
    binding_seventh: "교재의 여섯 개에는 없지만 정적 샘플러로 만들 수 있습니다: s6에 일곱 번째 정적 샘플러를 둡니다(테두리 색 {0}). 정적 샘플러에는 어떤 필터, 주소 모드, 바이어스, LOD 범위든 지정할 수 있고, 테두리 색만 D3D12_STATIC_BORDER_COLOR의 다섯 값으로 제한됩니다.",
    binding_heap: "BorderColor({0})가 정적 테두리 색 중 어느 것과도 다른 BORDER 샘플러이므로 샘플러 힙에만 담을 수 있습니다(셰이더에 보이는 샘플러 힙에 CreateSampler로 만들고, 루트 매개변수를 하나 더 두어 s6에 샘플러 테이블을 연결하고, SetDescriptorHeaps에 두 힙을 모두 지정합니다).",
    binding_w_ignored: "2D 텍스처에는 주소를 정할 w가 없어 AddressW({0})는 아무 영향이 없습니다: {1}일 때와 똑같이 샘플링하므로 코드에는 {1}을(를) 쓰고, 샘플러도 그 샘플러가 가는 곳에 둡니다.",
    out_of_range: "D3D12가 허용하는 범위를 벗어남: {0}.",
    range_mip_lod_bias: "MipLODBias {0}은(는) [D3D12_MIP_LOD_BIAS_MIN, D3D12_MIP_LOD_BIAS_MAX] = [-16, 15.99] 밖이어서 디버그 레이어가 보고합니다. 코드에는 {1}(으)로 씁니다",
    range_max_anisotropy: "ANISOTROPIC 필터의 MaxAnisotropy {0}은(는) 1-16(D3D12_MAX_MAXANISOTROPY) 밖이어서 디버그 레이어가 보고합니다. 코드에는 {1}(으)로 씁니다",
    range_min_above_max: "MinLOD {0} > MaxLOD {1}은(는) 잘못된 값입니다(디버그 레이어가 보고합니다). 실행되는 곳에서는 클램프 순서 때문에 MinLOD가 이겨 모든 샘플이 LOD {0}을(를) 씁니다",
    range_border_color: "BorderColor[{0}] = {1}은(는) D3D12가 허용하는 [0, 1] 밖입니다. 코드에는 {2}(으)로 씁니다",
    range_nan: "{0}이(가) NaN이어서 어떤 샘플러도 받지 않습니다. 코드에는 0으로 씁니다",
};
