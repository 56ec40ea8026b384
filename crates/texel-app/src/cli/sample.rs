//! `texel sample`: what the CPU reference sampler returns for one sample,
//! and with `--gpu` what the GPU returns for the same sample (one pixel
//! rendered through sampling.wgsl and read back), and their difference.

use anyhow::{Context, anyhow, bail};
use serde_json::json;
use std::path::Path;
use texel_core::RgbaImage;
use texel_core::d3d12_sampler::{AddressMode, Filter, Lod, SampleResult, SamplerDesc, Texture2d, sample};
use texel_core::mip::{ColorSpace, MipChain};
use texel_render::GpuContext;
use texel_render::probe::{ProbeLod, ProbeRequest, SamplerProbe};
use texel_render::sampling::plan_for;
use texel_render::texture::upload_rgba8_levels;

/// The generated textures `--texture` accepts by name, with the size each is made at.
const NAMED_TEXTURES: &[&str] = &[
    "checker",
    "coloured-mips",
    "address",
    "magnification",
    "wood-crate",
    "bricks",
    "tile",
    "stone",
    "grass",
    "water",
    "strip",
];
/// Side of the generated textures (the coloured-mip one gets nine levels).
const NAMED_SIZE: u32 = 256;

#[derive(Debug, clap::Args)]
pub struct SampleArgs {
    /// A .dds or .png/.jpg file, or a generated texture: checker, coloured-mips, address,
    /// magnification, wood-crate, bricks, tile, stone, grass, water.
    #[arg(long)]
    texture: String,
    /// A D3D12_FILTER name, with or without the D3D12_FILTER_ prefix.
    #[arg(long, default_value = "MIN_MAG_MIP_LINEAR")]
    filter: String,
    #[arg(long, default_value = "wrap")]
    address_u: String,
    #[arg(long, default_value = "wrap")]
    address_v: String,
    #[arg(long, default_value = "wrap")]
    address_w: String,
    /// Border colour r,g,b,a (linear).
    #[arg(long, default_value = "0,0,0,0", allow_hyphen_values = true)]
    border: String,
    /// Texture coordinate u,v.
    #[arg(long, allow_hyphen_values = true)]
    uv: String,
    /// The LOD, as SampleLevel.
    #[arg(long, conflicts_with_all = ["ddx", "ddy"], allow_hyphen_values = true)]
    lod: Option<f32>,
    /// d(u,v)/dx, as Sample / SampleGrad.
    #[arg(long, requires = "ddy", allow_hyphen_values = true)]
    ddx: Option<String>,
    /// d(u,v)/dy.
    #[arg(long, requires = "ddx", allow_hyphen_values = true)]
    ddy: Option<String>,
    /// MipLODBias.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    bias: f32,
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    min_lod: f32,
    /// MaxLOD (default D3D12_FLOAT32_MAX).
    #[arg(long, default_value_t = f32::MAX, allow_hyphen_values = true)]
    max_lod: f32,
    #[arg(long, default_value_t = 16)]
    max_anisotropy: u32,
    /// Also sample on the GPU and print the difference.
    #[arg(long)]
    gpu: bool,
    /// wgpu adapter name filter for --gpu (for example llvmpipe).
    #[arg(long)]
    adapter: Option<String>,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

fn floats<const N: usize>(text: &str, what: &str) -> anyhow::Result<[f32; N]> {
    let values: Vec<f32> = text
        .split(',')
        .map(|part| part.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| anyhow!("{what} `{text}` is not {N} comma-separated numbers"))?;
    values.try_into().map_err(|_| anyhow!("{what} `{text}` needs exactly {N} numbers"))
}

/// RGBA8 levels (level 0 first) and whether they are sRGB.
#[derive(Debug)]
struct Levels {
    levels: Vec<RgbaImage>,
    srgb: bool,
}

fn generated(name: &str) -> anyhow::Result<Levels> {
    use texel_core::{lab, procedural};
    let base = match name {
        "coloured-mips" => {
            return Ok(Levels { levels: lab::coloured_mips(NAMED_SIZE)?.levels, srgb: true });
        }
        "strip" => {
            // The lecture's 1D example: 256 texels in a row, texel i holding i (one level, UNORM).
            let size = texel_core::lecture::magnification::SLIDE_SIZE;
            let pixels = (0..size).flat_map(|i| [i as u8, 0, 0, 255]).collect();
            return Ok(Levels { levels: vec![RgbaImage::from_pixels(size, 1, pixels)?], srgb: false });
        }
        "checker" => lab::checker(NAMED_SIZE, 8)?,
        "address" => lab::address_texture(64)?,
        "magnification" => lab::magnification_texture()?,
        "wood-crate" => procedural::wood_crate(NAMED_SIZE)?,
        "bricks" => procedural::bricks(NAMED_SIZE)?,
        "tile" => procedural::tile(NAMED_SIZE)?,
        "stone" => procedural::stone(NAMED_SIZE)?,
        "grass" => procedural::grass(NAMED_SIZE)?,
        "water" => procedural::water(NAMED_SIZE)?,
        other => bail!("`{other}` is not a file or a generated texture; names are: {}", NAMED_TEXTURES.join(", ")),
    };
    Ok(Levels { levels: MipChain::generate(base, ColorSpace::Srgb)?.levels, srgb: true })
}

fn from_png(path: &Path) -> anyhow::Result<Levels> {
    let image = image::open(path).with_context(|| format!("reading {}", path.display()))?.to_rgba8();
    let base = RgbaImage::from_pixels(image.width(), image.height(), image.into_raw())?;
    Ok(Levels { levels: MipChain::generate(base, ColorSpace::Srgb)?.levels, srgb: true })
}

/// A DDS file's own chain, as stored (layer 0, face 0).
fn from_dds(path: &Path) -> anyhow::Result<(Texture2d, Option<Levels>)> {
    use texel_core::dds::{DdsFile, DdsLimits, DecodedPixels};
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let file = DdsFile::parse_owned(bytes, &DdsLimits::default())
        .with_context(|| format!("{} is not a usable DDS file", path.display()))?;
    let texture = file.to_texture2d(0, 0)?;
    let mut levels = Vec::new();
    let mut srgb = false;
    for mip in 0..file.mip_levels() {
        let decoded = file.decode(0, 0, mip, 0)?;
        match decoded.pixels {
            DecodedPixels::Rgba8 { srgb: is_srgb, pixels } => {
                srgb = is_srgb;
                levels.push(RgbaImage::from_pixels(decoded.width, decoded.height, pixels)?);
            }
            DecodedPixels::RgbaF32 { .. } => return Ok((texture, None)),
        }
    }
    Ok((texture, Some(Levels { levels, srgb })))
}

fn reference_texture(levels: &Levels) -> anyhow::Result<Texture2d> {
    let space = if levels.srgb { ColorSpace::Srgb } else { ColorSpace::Linear };
    Ok(Texture2d::from_mip_chain(&MipChain { levels: levels.levels.clone() }, space)?)
}

fn gpu_sample(
    args: &SampleArgs,
    desc: &SamplerDesc,
    levels: &Levels,
    uv: [f32; 2],
    lod: Lod,
) -> anyhow::Result<[f32; 4]> {
    let gpu = pollster::block_on(GpuContext::headless(args.adapter.as_deref()))?;
    let slices: Vec<(u32, u32, &[u8])> =
        levels.levels.iter().map(|l| (l.width, l.height, l.pixels.as_slice())).collect();
    let texture = upload_rgba8_levels(&gpu, "texel_sample::texture", &slices, levels.srgb)?;
    let mut probe = SamplerProbe::new(&gpu);
    let mut binding = probe.bind(&gpu, texture);
    let probe_lod = match lod {
        Lod::Explicit(value) => ProbeLod::Level(vec![value]),
        Lod::Gradients { ddx, ddy } => ProbeLod::Grad { ddx, ddy },
    };
    // One pixel whose centre (0.5, 0.5) lands exactly on `uv`.
    let request = ProbeRequest { width: 1, height: 1, origin: uv, step: [0.0, 0.0], lod: probe_lod };
    let values = probe.run(&gpu, &mut binding, &plan_for(&gpu.caps, desc), &request)?;
    if let Some(error) = gpu.errors.take().into_iter().next() {
        bail!("the GPU reported: {error}");
    }
    values.first().copied().ok_or_else(|| anyhow!("the GPU returned no sample"))
}

pub fn run(args: &SampleArgs) -> anyhow::Result<()> {
    let filter = Filter::from_d3d12_name(&args.filter)?;
    let desc = SamplerDesc {
        filter,
        address_u: AddressMode::from_name(&args.address_u)?,
        address_v: AddressMode::from_name(&args.address_v)?,
        address_w: AddressMode::from_name(&args.address_w)?,
        mip_lod_bias: args.bias,
        max_anisotropy: args.max_anisotropy,
        border_color: floats::<4>(&args.border, "--border")?,
        min_lod: args.min_lod,
        max_lod: args.max_lod,
        // The reference sampler refuses COMPARISON_ filters (colour sampling only).
        comparison_func: texel_core::d3d12_sampler::ComparisonFunc::default(),
    };
    desc.validate()?;
    let uv = floats::<2>(&args.uv, "--uv")?;
    let lod = match (args.lod, &args.ddx, &args.ddy) {
        (Some(lod), _, _) => Lod::Explicit(lod),
        (None, Some(ddx), Some(ddy)) => {
            Lod::Gradients { ddx: floats::<2>(ddx, "--ddx")?, ddy: floats::<2>(ddy, "--ddy")? }
        }
        _ => bail!("give either --lod L (as SampleLevel) or --ddx a,b --ddy c,d (as Sample)"),
    };
    let path = Path::new(&args.texture);
    let is_file = path.extension().is_some() && path.exists();
    let (texture, gpu_levels) = if !is_file {
        let levels = generated(&args.texture)?;
        (reference_texture(&levels)?, Some(levels))
    } else if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("dds")) {
        from_dds(path)?
    } else {
        let levels = from_png(path)?;
        (reference_texture(&levels)?, Some(levels))
    };
    let SampleResult { color, report } = sample(&texture, &desc, uv, lod, 0.0)?;
    let gpu = if args.gpu {
        let levels =
            gpu_levels.as_ref().ok_or_else(|| anyhow!("--gpu takes 8-bit textures; this DDS decodes to float"))?;
        Some(gpu_sample(args, &desc, levels, uv, lod)?)
    } else {
        None
    };
    let difference = gpu.map(|g| std::array::from_fn::<f32, 4, _>(|c| g[c] - color[c]));
    if args.json {
        let mut object = json!({
            "cpu": color,
            "lod": report.clamped_lod,
            "computed_lod": report.computed_lod,
            "biased_lod": report.biased_lod,
            "magnified": report.magnified,
            "anisotropy_ratio": report.anisotropy_ratio,
            "levels": report.levels,
            "taps": report.taps,
            "filter": filter.short_name(),
        });
        if let (Some(g), Some(d)) = (gpu, difference) {
            object["gpu"] = json!(g);
            object["difference"] = json!(d);
        }
        println!("{}", serde_json::to_string_pretty(&object)?);
        return Ok(());
    }
    println!("{} at uv ({}, {}), U {} V {}", filter.d3d12_name(), uv[0], uv[1], desc.address_u, desc.address_v);
    println!(
        "LOD {} -> biased {} -> clamped {} ({}), anisotropy {}",
        report.computed_lod,
        report.biased_lod,
        report.clamped_lod,
        if report.magnified { "magnified" } else { "minified" },
        report.anisotropy_ratio
    );
    for level in &report.levels {
        println!("  level {} ({} x {}) weight {}", level.level, level.width, level.height, level.weight);
    }
    for tap in report.taps.iter().filter(|t| t.weight > 0.0) {
        let texel = tap.texel.map_or("border".to_owned(), |[x, y]| format!("({x}, {y})"));
        println!(
            "  tap level {} {:?} -> {texel} weight {:.4} value {:?}",
            tap.level, tap.unaddressed, tap.weight, tap.value
        );
    }
    println!("cpu  {color:?}");
    if let (Some(g), Some(d)) = (gpu, difference) {
        println!("gpu  {g:?}");
        println!("diff {d:?}");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_parse_and_bad_ones_explain_themselves() {
        assert_eq!(floats::<2>("0.5, -1", "--uv").expect("valid"), [0.5, -1.0]);
        assert!(floats::<2>("0.5", "--uv").unwrap_err().to_string().contains("exactly 2"));
        assert!(floats::<4>("a,b,c,d", "--border").unwrap_err().to_string().contains("comma-separated"));
    }

    #[test]
    fn every_named_texture_exists() {
        for name in NAMED_TEXTURES {
            assert!(generated(name).is_ok(), "{name}");
        }
        assert!(generated("no-such").unwrap_err().to_string().contains("names are"));
    }
}
