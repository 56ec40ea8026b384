//! The GPU samples as the CPU reference does (docs/ARCHITECTURE.md, "Sampler semantics").
//!
//! Every standard filter x AddressU x AddressV x border colour (three
//! presets and one custom) is sampled on the GPU through `sampling.wgsl`
//! (the probe) and compared, pixel by pixel, with `texel_core::d3d12_sampler::sample`:
//! - at four explicit LODs (SampleLevel: magnified, and three fractional LODs
//!   that exercise point, bilinear and trilinear),
//! - with derivatives from the pixel grid (Sample) at an isotropic minification,
//! - on the app's path (BORDER emulated in the shader) and, where the device
//!   has it and the colour is one of its three, on the native ClampToBorder path.
//!
//! Tolerances: point exact; bilinear (one level, linear taps) within 2/255;
//! trilinear within [`TRILINEAR_TOLERANCE`]; hardware anisotropic filtering
//! within [`HARDWARE_ANISOTROPIC_TOLERANCE`] (vendors choose their own
//! footprints; the shader's manual path follows the reference exactly).
//! The measured maxima are printed per class and path.
//!
//! `TEXEL_ADAPTER` picks the adapter (default `llvmpipe`, lavapipe).

use std::collections::BTreeMap;
use texel_core::d3d12_sampler::{
    AddressMode, Filter, FilterMode, FilterReduction, Level, Lod, SamplerDesc, Texture2d, sample,
};
use texel_core::random::SplitMix64;
use texel_core::sampler_plan::{PlanOptions, SamplePath, SamplerPlan, plan};
use texel_render::GpuContext;
use texel_render::probe::{ProbeLod, ProbeRequest, SamplerProbe};
use texel_render::sampling::{SampledBinding, backend_support};
use texel_render::texture::upload_rgba8_levels;

/// Exact: a point sample returns one texel's value (tiny slack for the
/// unorm-to-float conversion's last bit).
const POINT_TOLERANCE: f32 = 1e-6;
/// docs/ARCHITECTURE.md, "Sampler semantics": bilinear RGBA8 within 2/255.
const BILINEAR_TOLERANCE: f32 = 2.0 / 255.0;
/// Trilinear at a given LOD (SampleLevel, or the shader's own LOD on the
/// manual path): two bilinear results blended by frac(LOD), each within the
/// bilinear bound, and the blend weight rounded by the hardware.
const TRILINEAR_TOLERANCE: f32 = 4.0 / 255.0;
/// Trilinear with the hardware's own LOD (Sample, SampleGrad on the hardware
/// path): the device computes log2 of the footprint itself, approximately
/// (lavapipe's LOD is off by up to about 0.05 against the exact log2, which
/// moves the mip blend weight by as much). Measured maxima are printed.
const TRILINEAR_HARDWARE_LOD_TOLERANCE: f32 = 8.0 / 255.0;
/// Hardware anisotropic filtering is implementation-defined (D3D and Vulkan
/// let each vendor pick its taps along the footprint; lavapipe even filters
/// SampleLevel anisotropically). On the random texture it is reported, not
/// compared; [`anisotropic_hardware_filters_a_linear_ramp_exactly`] checks it on
/// a texture where every symmetric footprint must give the same answer.
const HARDWARE_ANISOTROPIC_TOLERANCE: f32 = f32::INFINITY;
/// A linear ramp averaged over any symmetric footprint is the ramp's value at
/// the centre, within the texels' 8-bit rounding and the hardware's tap
/// placement and weights (lavapipe: 4.3/255 at most).
const RAMP_TOLERANCE: f32 = 6.0 / 255.0;
/// The GPU's sRGB-to-linear decode against the exact transfer function,
/// added to every tolerance on sRGB textures. Measured: lavapipe 0.30/255,
/// NVIDIA H100 (driver 580.159) 0.79/255; both decode through tables.
const SRGB_DECODE_SLACK: f32 = 1.0 / 255.0;

/// 8 x 8 with its four levels (8, 4, 2, 1): small, so every level and both
/// edges of every address mode show in a 32-pixel probe.
const TEXTURE_SIZE: u32 = 8;
const PROBE_SIDE: u32 = 32;
/// uv from -1.25 to 2.25: three and a half copies, so each mode's behaviour
/// below 0, inside and above 1 is sampled. 7/64 uv per pixel puts every pixel
/// centre at least 1/16 texel (level 0) from a texel edge, so point sampling
/// never sits on a boundary where rounding could pick either texel.
const PROBE_ORIGIN: f32 = -1.25;
const PROBE_STEP: f32 = 7.0 / 64.0;
/// Magnified; then mip 0 (min filter); levels 1/2 (trilinear 0.3); levels 2/3
/// (0.6). None is x.5, where mip point's floor(L + 0.5) could round either way.
const LEVEL_LODS: [f32; 4] = [-0.7, 0.35, 1.3, 2.6];
/// Sample with 2.6 level-0 texels per pixel: LOD log2(2.6) = 1.38.
const MINIFIED_STEP: f32 = 2.6 / TEXTURE_SIZE as f32;
const BORDERS: [[f32; 4]; 4] =
    [[0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [1.0, 1.0, 1.0, 1.0], [0.25, 0.5, 0.75, 0.6]];

fn gpu() -> GpuContext {
    texel_render::testing::gpu("the sampler exactness tests")
}

/// Random RGBA8 texels on every level, so each tap is told apart.
fn random_levels(seed: u64) -> Vec<(u32, u32, Vec<u8>)> {
    let mut random = SplitMix64::new(seed);
    let mut levels = Vec::new();
    let mut side = TEXTURE_SIZE;
    loop {
        let bytes = (0..side * side * 4).map(|_| (random.next_u64() >> 56) as u8).collect();
        levels.push((side, side, bytes));
        if side == 1 {
            break;
        }
        side /= 2;
    }
    levels
}

/// The same texels as the CPU reference reads them (Unorm: value / 255).
fn reference_texture(levels: &[(u32, u32, Vec<u8>)]) -> Texture2d {
    let levels = levels
        .iter()
        .map(|(w, h, bytes)| {
            let texels = bytes.chunks_exact(4).map(|p| std::array::from_fn(|c| f32::from(p[c]) / 255.0)).collect();
            Level::new(*w, *h, texels).expect("consistent level")
        })
        .collect();
    Texture2d::new(levels).expect("consistent chain")
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Class {
    Point,
    Bilinear,
    Trilinear,
    TrilinearHardwareLod,
    HardwareAnisotropic,
}

impl Class {
    fn tolerance(self) -> f32 {
        match self {
            Self::Point => POINT_TOLERANCE,
            Self::Bilinear => BILINEAR_TOLERANCE,
            Self::Trilinear => TRILINEAR_TOLERANCE,
            Self::TrilinearHardwareLod => TRILINEAR_HARDWARE_LOD_TOLERANCE,
            Self::HardwareAnisotropic => HARDWARE_ANISOTROPIC_TOLERANCE,
        }
    }
}

/// Which tolerance a reference sample falls under.
fn classify(
    report: &texel_core::d3d12_sampler::SampleReport,
    path: SamplePath,
    desc: &SamplerDesc,
    lod: &Lod,
) -> Class {
    let hardware_lod = path == SamplePath::Hardware && matches!(lod, Lod::Gradients { .. });
    if desc.filter.is_anisotropic() && path == SamplePath::Hardware {
        return Class::HardwareAnisotropic;
    }
    if report.levels.len() > 1 {
        return if hardware_lod { Class::TrilinearHardwareLod } else { Class::Trilinear };
    }
    match report.texel_filter {
        FilterMode::Point => Class::Point,
        FilterMode::Linear => Class::Bilinear,
    }
}

/// Largest error seen per (path, class), for the printed table.
#[derive(Default)]
struct Errors {
    max: BTreeMap<(String, Class), (f32, usize)>,
    failures: Vec<String>,
}

struct Bench {
    gpu: GpuContext,
    probe: SamplerProbe,
    binding: SampledBinding,
    reference: Texture2d,
    /// Added to every tolerance (the sRGB decode's own error).
    slack: f32,
    /// Overrides every class's tolerance (the ramp test).
    tolerance: Option<f32>,
}

impl Bench {
    fn new() -> Self {
        let gpu = gpu();
        let levels = random_levels(0x7e11_ab);
        let reference = reference_texture(&levels);
        let slices: Vec<(u32, u32, &[u8])> = levels.iter().map(|(w, h, b)| (*w, *h, b.as_slice())).collect();
        let texture = upload_rgba8_levels(&gpu, "sampler_exactness::texture", &slices, false).expect("texture");
        let probe = SamplerProbe::new(&gpu);
        let binding = probe.bind(&gpu, texture);
        Self { gpu, probe, binding, reference, slack: 0.0, tolerance: None }
    }

    fn renew_probe(&mut self) {
        self.probe = SamplerProbe::new(&self.gpu);
        self.binding = self.probe.bind(&self.gpu, self.binding.texture().clone());
    }

    fn check(
        &mut self,
        label: &str,
        desc: &SamplerDesc,
        plan: &SamplerPlan,
        request: &ProbeRequest,
        errors: &mut Errors,
    ) {
        let gpu_values = match self.probe.run(&self.gpu, &mut self.binding, plan, request) {
            Ok(values) => values,
            Err(err) => {
                errors.failures.push(format!("{label}: the probe failed: {err}"));
                return;
            }
        };
        let device_errors = self.gpu.errors.take();
        if !device_errors.is_empty() {
            errors.failures.push(format!("{label}: wgpu reported {device_errors:?}"));
            return;
        }
        let path_name = format!("{:?}", plan.path);
        let mut worst: Option<(f32, String)> = None;
        for y in 0..request.height {
            for x in 0..request.width {
                let uv = request.uv(x, y);
                let lod = match &request.lod {
                    ProbeLod::Implicit => Lod::Gradients { ddx: [request.step[0], 0.0], ddy: [0.0, request.step[1]] },
                    ProbeLod::Level(lods) => Lod::Explicit(lods[request.lod_index(y)]),
                    ProbeLod::Grad { ddx, ddy } => Lod::Gradients { ddx: *ddx, ddy: *ddy },
                };
                let reference = sample(&self.reference, desc, uv, lod, 0.0).expect("valid reference sample");
                let class = classify(&reference.report, plan.path, desc, &lod);
                let got = gpu_values[(y * request.width + x) as usize];
                let error = (0..4).map(|c| (got[c] - reference.color[c]).abs()).fold(0.0, f32::max);
                let tolerance = self.tolerance.unwrap_or(class.tolerance()) + self.slack;
                let entry = errors.max.entry((path_name.clone(), class)).or_insert((0.0, 0));
                entry.0 = entry.0.max(error);
                entry.1 += 1;
                if error > tolerance && worst.as_ref().is_none_or(|(e, _)| error > *e) {
                    worst = Some((
                        error,
                        format!(
                            "{label}: pixel ({x}, {y}) uv {uv:?}: GPU {got:?}, reference {:?} ({class:?}, error {error}, \
                             tolerance {tolerance}; LOD {}, levels {:?})",
                            reference.color, reference.report.clamped_lod, reference.report.levels
                        ),
                    ));
                }
            }
        }
        if let Some((_, message)) = worst {
            errors.failures.push(message);
        }
    }
}

fn standard_filters() -> impl Iterator<Item = Filter> {
    Filter::ALL.into_iter().filter(|f| f.reduction() == FilterReduction::Standard)
}

fn level_request() -> ProbeRequest {
    ProbeRequest {
        width: PROBE_SIDE,
        height: PROBE_SIDE * LEVEL_LODS.len() as u32,
        origin: [PROBE_ORIGIN; 2],
        step: [PROBE_STEP; 2],
        lod: ProbeLod::Level(LEVEL_LODS.to_vec()),
    }
}

fn implicit_request(step: [f32; 2]) -> ProbeRequest {
    ProbeRequest { width: PROBE_SIDE, height: PROBE_SIDE, origin: [PROBE_ORIGIN; 2], step, lod: ProbeLod::Implicit }
}

fn report(name: &str, bench: &Bench, errors: &Errors) {
    println!("{name} on {} ({:?}): max error per path and class", bench.gpu.caps.adapter_name, bench.gpu.caps.backend);
    for ((path, class), (max, count)) in &errors.max {
        println!("  {path:8} {class:20?} max {max:.6} ({:.2}/255) over {count} samples", max * 255.0);
    }
}

fn finish(name: &str, bench: &Bench, errors: Errors) {
    report(name, bench, &errors);
    assert!(
        errors.failures.is_empty(),
        "{} combination(s) differ from the CPU reference:\n{}",
        errors.failures.len(),
        errors.failures.join("\n")
    );
}

#[test]
fn every_filter_address_and_border_matches_the_reference() {
    let mut bench = Bench::new();
    let support = backend_support(&bench.gpu.caps);
    let mut errors = Errors::default();
    let level = level_request();
    let minified = implicit_request([MINIFIED_STEP; 2]);
    for filter in standard_filters() {
        for address_u in AddressMode::ALL {
            // A fresh pipeline every few sampler states: lavapipe keeps a
            // compiled shader variant per sampler state (several MB each)
            // for as long as the pipeline lives.
            bench.renew_probe();
            for address_v in AddressMode::ALL {
                for border_color in BORDERS {
                    let desc = SamplerDesc {
                        filter,
                        address_u,
                        address_v,
                        border_color,
                        max_anisotropy: 8,
                        ..SamplerDesc::default()
                    };
                    let label = format!("{} U {address_u} V {address_v} border {border_color:?}", filter.short_name());
                    let app = plan(&desc, support, PlanOptions::default());
                    bench.check(&format!("{label}, SampleLevel"), &desc, &app, &level, &mut errors);
                    bench.check(&format!("{label}, Sample"), &desc, &app, &minified, &mut errors);
                    let native = plan(&desc, support, PlanOptions { native_border: true });
                    if native.path != app.path {
                        bench.check(
                            &format!("{label}, SampleLevel, native border"),
                            &desc,
                            &native,
                            &level,
                            &mut errors,
                        );
                        bench.check(&format!("{label}, Sample, native border"), &desc, &native, &minified, &mut errors);
                    }
                }
            }
        }
    }
    if support.clamp_to_border {
        assert!(errors.max.keys().any(|(path, _)| path == "Hardware"), "the native border path ran");
    }
    finish("every filter x address x border", &bench, errors);
}

#[test]
fn lod_bias_and_clamps_match_the_reference_on_both_paths() {
    let mut bench = Bench::new();
    let support = backend_support(&bench.gpu.caps);
    let mut errors = Errors::default();
    // (MipLODBias, MinLOD, MaxLOD): bias up and down, a floor, a ceiling,
    // MinLOD above MaxLOD (MinLOD wins), a negative MinLOD and MaxLOD.
    let controls = [
        (0.75, 0.0, f32::MAX),
        (-1.2, 0.0, f32::MAX),
        (0.0, 1.4, f32::MAX),
        (0.0, 0.0, 0.6),
        (0.3, 2.2, 1.0),
        (0.0, -3.0, -1.0),
    ];
    for filter in [
        Filter::MinMagMipPoint,
        Filter::MinMagMipLinear,
        Filter::MinLinearMagPointMipLinear,
        Filter::MinPointMagLinearMipPoint,
    ] {
        for address in [AddressMode::Wrap, AddressMode::Border, AddressMode::MirrorOnce] {
            for (mip_lod_bias, min_lod, max_lod) in controls {
                let desc = SamplerDesc {
                    filter,
                    address_u: address,
                    address_v: address,
                    border_color: BORDERS[3],
                    mip_lod_bias,
                    min_lod,
                    max_lod,
                    ..SamplerDesc::default()
                };
                let app = plan(&desc, support, PlanOptions::default());
                let label =
                    format!("{} {address} bias {mip_lod_bias} MinLOD {min_lod} MaxLOD {max_lod}", filter.short_name());
                bench.check(&format!("{label}, SampleLevel"), &desc, &app, &level_request(), &mut errors);
                bench.check(
                    &format!("{label}, Sample"),
                    &desc,
                    &app,
                    &implicit_request([MINIFIED_STEP; 2]),
                    &mut errors,
                );
            }
        }
    }
    finish("LOD bias and clamps", &bench, errors);
}

#[test]
fn anisotropic_footprints_match_the_reference() {
    let mut bench = Bench::new();
    let support = backend_support(&bench.gpu.caps);
    let mut errors = Errors::default();
    // 5.2 x 1.3 texels per pixel: ratio 4, LOD log2(1.3) from the minor axis.
    let stretched = implicit_request([4.0 * 1.3 / TEXTURE_SIZE as f32, 1.3 / TEXTURE_SIZE as f32]);
    let grad = ProbeRequest {
        lod: ProbeLod::Grad { ddx: [0.05, 0.6], ddy: [0.3, -0.02] },
        ..implicit_request([PROBE_STEP; 2])
    };
    for max_anisotropy in [1, 2, 4, 8, 16] {
        for address in [AddressMode::Wrap, AddressMode::Clamp, AddressMode::Border] {
            let desc = SamplerDesc {
                filter: Filter::Anisotropic,
                address_u: address,
                address_v: address,
                border_color: BORDERS[3],
                max_anisotropy,
                ..SamplerDesc::default()
            };
            let app = plan(&desc, support, PlanOptions::default());
            let label = format!("ANISOTROPIC x{max_anisotropy} {address}");
            bench.check(&format!("{label}, Sample"), &desc, &app, &stretched, &mut errors);
            bench.check(&format!("{label}, SampleGrad"), &desc, &app, &grad, &mut errors);
        }
    }
    finish("anisotropic footprints", &bench, errors);
}

#[test]
fn srgb_textures_filter_in_linear_space_and_borders_stay_linear() {
    let gpu = gpu();
    let levels = random_levels(0x5eb6);
    let slices: Vec<(u32, u32, &[u8])> = levels.iter().map(|(w, h, b)| (*w, *h, b.as_slice())).collect();
    let texture = upload_rgba8_levels(&gpu, "sampler_exactness::srgb", &slices, true).expect("texture");
    let reference = Texture2d::new(
        levels.iter().map(|(w, h, bytes)| Level::from_srgb_rgba8(*w, *h, bytes).expect("level")).collect(),
    )
    .expect("chain");
    let probe = SamplerProbe::new(&gpu);
    let binding = probe.bind(&gpu, texture);
    let mut bench = Bench { gpu, probe, binding, reference, slack: SRGB_DECODE_SLACK, tolerance: None };
    let support = backend_support(&bench.gpu.caps);
    let mut errors = Errors::default();
    for filter in [Filter::MinMagMipPoint, Filter::MinMagMipLinear] {
        let desc = SamplerDesc {
            filter,
            address_u: AddressMode::Border,
            address_v: AddressMode::Mirror,
            border_color: BORDERS[3],
            ..SamplerDesc::default()
        };
        let app = plan(&desc, support, PlanOptions::default());
        bench.check(&format!("sRGB {}", filter.short_name()), &desc, &app, &level_request(), &mut errors);
    }
    finish("sRGB", &bench, errors);
}

/// 64 x 64 with 7 levels whose red is u and green is v at every texel centre
/// (the box-filtered mips of a linear ramp are the same ramp).
fn ramp_levels() -> Vec<(u32, u32, Vec<u8>)> {
    let mut levels = Vec::new();
    let mut side = 64u32;
    loop {
        let mut bytes = Vec::with_capacity((side * side * 4) as usize);
        for y in 0..side {
            for x in 0..side {
                let centre = |i: u32| ((i as f32 + 0.5) / side as f32 * 255.0).round() as u8;
                bytes.extend_from_slice(&[centre(x), centre(y), 128, 255]);
            }
        }
        levels.push((side, side, bytes));
        if side == 1 {
            break;
        }
        side /= 2;
    }
    levels
}

#[test]
fn anisotropic_hardware_filters_a_linear_ramp_exactly() {
    let gpu = gpu();
    let levels = ramp_levels();
    let slices: Vec<(u32, u32, &[u8])> = levels.iter().map(|(w, h, b)| (*w, *h, b.as_slice())).collect();
    let texture = upload_rgba8_levels(&gpu, "sampler_exactness::ramp", &slices, false).expect("texture");
    let probe = SamplerProbe::new(&gpu);
    let binding = probe.bind(&gpu, texture);
    let reference = reference_texture(&levels);
    let mut bench = Bench { gpu, probe, binding, reference, slack: 0.0, tolerance: Some(RAMP_TOLERANCE) };
    let support = backend_support(&bench.gpu.caps);
    let mut errors = Errors::default();
    // Footprints up to 8 x 2 texels of level 0 around uv 0.35-0.65, where no
    // level up to 3 (8 x 8) reaches the clamped edge.
    let texel = 1.0 / 64.0;
    let requests = [
        ProbeRequest {
            width: 16,
            height: 16,
            origin: [0.35, 0.35],
            step: [4.0 * texel, texel],
            lod: ProbeLod::Implicit,
        },
        ProbeRequest {
            width: 16,
            height: 16,
            origin: [0.35, 0.35],
            step: [texel, 6.0 * texel],
            lod: ProbeLod::Implicit,
        },
        ProbeRequest {
            width: 16,
            height: 16,
            origin: [0.35, 0.35],
            step: [0.3 * texel, 0.3 * texel],
            lod: ProbeLod::Grad { ddx: [5.0 * texel, 3.0 * texel], ddy: [-0.6 * texel, 1.0 * texel] },
        },
    ];
    for max_anisotropy in [2, 4, 8, 16] {
        let desc = SamplerDesc {
            filter: Filter::Anisotropic,
            address_u: AddressMode::Clamp,
            address_v: AddressMode::Clamp,
            max_anisotropy,
            ..SamplerDesc::default()
        };
        let app = plan(&desc, support, PlanOptions::default());
        for (index, request) in requests.iter().enumerate() {
            bench.check(
                &format!("ramp ANISOTROPIC x{max_anisotropy} footprint {index}"),
                &desc,
                &app,
                request,
                &mut errors,
            );
        }
    }
    finish("anisotropic ramp", &bench, errors);
}
