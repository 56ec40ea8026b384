//! CPU cost of texel-core's work, each figure beside its baseline from the
//! same run where one exists:
//!
//! - `dds_parse/{legacy,dx10}`: `DdsFile::parse` of a small file (16 x 16,
//!   full chain), so the header, the layout and the limits dominate, not the
//!   copy of the data.
//! - `bc_decode/<format>/{texel,bcdec_rs}`: one 1024 x 1024 level through
//!   `DdsFile::decode`, and `bcdec_rs` called directly on the same blocks
//!   straight into the output image (the wrapper's overhead). BC1 / BC3 /
//!   BC7 are our own encoder's output (`encode_dds`); BC6H, which it does not
//!   write, is random blocks of valid modes.
//! - `mip_generate/{srgb,linear}`: `MipChain::generate` of a 2048 x 2048 RGBA8
//!   image (the full chain; throughput counts level-0 texels).
//! - `sampler/{point,trilinear,anisotropic_16x}`: the reference sampler per
//!   sample on a 1024 x 1024 texture with its full chain.
//! - `waves/step_*`: one solver step from moving water (the book's 128 x 128
//!   grid, and 200 x 200).
//! - `mesh/*`: the book's `CreateGrid` / Hills land / `CreateSphere`.
//! - `open_bc7_4096/*`: a 4096 x 4096 BC7 file with a full chain: parse
//!   (read + validate) and decode level 0, as the app does where BC is not
//!   native; `parse` alone beside it.
//!
//! `cargo bench -p texel-core --bench cpu` (about 2 minutes).

use std::hint::black_box;
use std::num::NonZeroU32;
use std::time::{Duration, Instant};

use criterion::{
    BatchSize, BenchmarkGroup, BenchmarkId, Criterion, SamplingMode, Throughput, criterion_group, criterion_main,
};
use dds::header::{Dx10Header, DxgiFormat as CrateDxgi, Header};
use texel_core::RgbaImage;
use texel_core::d3d12_sampler::{Filter, Lod, SamplerDesc, Texture2d, sample};
use texel_core::dds::{DdsFile, DdsLimits, EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind, encode_dds};
use texel_core::geometry::{create_grid, create_hills, create_sphere};
use texel_core::mip::{ColorSpace, MipChain};
use texel_core::procedural;
use texel_core::random::SplitMix64;
use texel_core::waves::{WaveParams, Waves};

/// Short warm-up and measurement so the whole run stays near two minutes.
fn quick<M: criterion::measurement::Measurement>(group: &mut BenchmarkGroup<'_, M>, samples: usize, seconds: f64) {
    group.sample_size(samples);
    group.warm_up_time(Duration::from_millis(500));
    group.measurement_time(Duration::from_secs_f64(seconds));
}

fn options(format: EncodeFormat, srgb: bool, mips: bool, header: HeaderKind) -> EncodeOptions {
    EncodeOptions { format, srgb, mips, header, cube: false, quality: EncodeQuality::Fast }
}

fn random_image(size: u32, seed: u64) -> RgbaImage {
    let mut random = SplitMix64::new(seed);
    let mut pixels = vec![0u8; size as usize * size as usize * 4];
    for chunk in pixels.chunks_exact_mut(8) {
        chunk.copy_from_slice(&random.next_u64().to_le_bytes());
    }
    RgbaImage::from_pixels(size, size, pixels).expect("size matches")
}

/// A DX10 file of one level from raw blocks (formats our writer does not produce).
fn dx10_file(width: u32, height: u32, format: CrateDxgi, levels: &[&[u8]]) -> Vec<u8> {
    let mut header = Dx10Header::new_image(width, height, format);
    header.mipmap_count = NonZeroU32::new(levels.len() as u32).expect("at least one level");
    let mut out = Vec::new();
    Header::Dx10(header).write(&mut out).expect("header writes");
    for level in levels {
        out.extend_from_slice(level);
    }
    out
}

/// Random BC6H blocks whose mode is not one of the four reserved ones
/// (a reserved mode decodes to black without touching the rest).
fn random_bc6h_blocks(count: usize, seed: u64) -> Vec<u8> {
    let mut random = SplitMix64::new(seed);
    let mut out = Vec::with_capacity(count * 16);
    while out.len() < count * 16 {
        let block = [random.next_u64().to_le_bytes(), random.next_u64().to_le_bytes()].concat();
        let mode = block[0] & 0x1f;
        if mode & 0b11 == 0b11 && mode & 0x10 != 0 {
            continue;
        }
        out.extend_from_slice(&block);
    }
    out
}

fn timed<T>(what: &str, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let value = f();
    eprintln!("setup: {what} in {:.2} s", start.elapsed().as_secs_f64());
    value
}

fn dds_parse(c: &mut Criterion) {
    let image = random_image(16, 1);
    let legacy = encode_dds(std::slice::from_ref(&image), &options(EncodeFormat::Bc1, false, true, HeaderKind::Legacy))
        .expect("legacy BC1 file");
    let dx10 = encode_dds(&[image], &options(EncodeFormat::Bc7, true, true, HeaderKind::Dx10)).expect("DX10 BC7 file");
    let limits = DdsLimits::default();
    for (bytes, kind) in [(&legacy, HeaderKind::Legacy), (&dx10, HeaderKind::Dx10)] {
        let file = DdsFile::parse(bytes, &limits).expect("parses");
        assert_eq!((file.header_kind(), file.mip_levels()), (kind, 5));
    }
    let mut group = c.benchmark_group("dds_parse");
    quick(&mut group, 50, 2.0);
    group.throughput(Throughput::Elements(1));
    group.bench_function("legacy", |b| b.iter(|| DdsFile::parse(black_box(&legacy), &limits)));
    group.bench_function("dx10", |b| b.iter(|| DdsFile::parse(black_box(&dx10), &limits)));
    group.finish();
}

/// bcdec_rs straight into an RGBA8 image (pitch = the image's row), no wrapper.
fn bcdec_rgba8(blocks: &[u8], block_bytes: usize, size: usize, decode: fn(&[u8], &mut [u8], usize)) -> Vec<u8> {
    let pitch = size * 4;
    let blocks_x = size / 4;
    let mut out = vec![0u8; size * pitch];
    for (index, block) in blocks.chunks_exact(block_bytes).enumerate() {
        let (bx, by) = (index % blocks_x, index / blocks_x);
        decode(block, &mut out[by * 4 * pitch + bx * 16..], pitch);
    }
    out
}

/// bcdec_rs BC6H straight into an RGB f32 image (its native layout).
fn bcdec_bc6h(blocks: &[u8], size: usize) -> Vec<f32> {
    let pitch = size * 3;
    let blocks_x = size / 4;
    let mut out = vec![0f32; size * pitch];
    for (index, block) in blocks.chunks_exact(16).enumerate() {
        let (bx, by) = (index % blocks_x, index / blocks_x);
        bcdec_rs::bc6h_float(block, &mut out[by * 4 * pitch + bx * 12..], pitch, false);
    }
    out
}

fn bc_decode(c: &mut Criterion) {
    const SIZE: u32 = 1024;
    let image = timed("wood_crate(1024)", || procedural::wood_crate(SIZE).expect("texture"));
    let limits = DdsLimits::default();
    let encode = |format, srgb| {
        timed(&format!("encode {format:?} 1024"), || {
            let bytes = encode_dds(std::slice::from_ref(&image), &options(format, srgb, false, HeaderKind::Dx10))
                .expect("encodes");
            DdsFile::parse_owned(bytes, &limits).expect("parses")
        })
    };
    let bc6h_blocks = random_bc6h_blocks((SIZE as usize / 4).pow(2), 6);
    let bc6h = DdsFile::parse_owned(dx10_file(SIZE, SIZE, CrateDxgi::BC6H_UF16, &[&bc6h_blocks]), &limits)
        .expect("BC6H file parses");
    let files = [
        ("bc1", encode(EncodeFormat::Bc1, true), 8, bcdec_rs::bc1 as fn(&[u8], &mut [u8], usize)),
        ("bc3", encode(EncodeFormat::Bc3, true), 16, bcdec_rs::bc3),
        ("bc7", encode(EncodeFormat::Bc7, true), 16, bcdec_rs::bc7),
    ];

    let mut group = c.benchmark_group("bc_decode");
    quick(&mut group, 20, 3.0);
    group.throughput(Throughput::Elements(u64::from(SIZE * SIZE)));
    let size = SIZE as usize;
    for (name, file, block_bytes, decode) in &files {
        let blocks = file.surface_bytes(0, 0, 0).expect("level 0");
        // Same texels both ways (the wrapper copies block by block).
        match file.decode(0, 0, 0, 0).expect("decodes").pixels {
            texel_core::dds::DecodedPixels::Rgba8 { pixels, .. } => {
                assert!(pixels == bcdec_rgba8(blocks, *block_bytes, size, *decode), "{name}: same texels");
            }
            _ => panic!("{name} decodes to RGBA8"),
        }
        group.bench_function(BenchmarkId::new(*name, "texel"), |b| b.iter(|| black_box(file).decode(0, 0, 0, 0)));
        group.bench_function(BenchmarkId::new(*name, "bcdec_rs"), |b| {
            b.iter(|| bcdec_rgba8(black_box(blocks), *block_bytes, size, *decode))
        });
    }
    let blocks = bc6h.surface_bytes(0, 0, 0).expect("level 0");
    group.bench_function(BenchmarkId::new("bc6h", "texel"), |b| b.iter(|| black_box(&bc6h).decode(0, 0, 0, 0)));
    group.bench_function(BenchmarkId::new("bc6h", "bcdec_rs"), |b| b.iter(|| bcdec_bc6h(black_box(blocks), size)));
    group.finish();
}

fn mip_generate(c: &mut Criterion) {
    const SIZE: u32 = 2048;
    let image = random_image(SIZE, 2);
    assert_eq!(MipChain::generate(image.clone(), ColorSpace::Srgb).expect("chain").levels.len(), 12);
    let mut group = c.benchmark_group("mip_generate");
    quick(&mut group, 10, 4.0);
    group.sampling_mode(SamplingMode::Flat);
    group.throughput(Throughput::Elements(u64::from(SIZE * SIZE)));
    for (name, space) in [("srgb", ColorSpace::Srgb), ("linear", ColorSpace::Linear)] {
        group.bench_function(name, |b| {
            b.iter_batched(|| image.clone(), |base| MipChain::generate(base, space), BatchSize::PerIteration)
        });
    }
    group.finish();
}

fn sampler(c: &mut Criterion) {
    const SIZE: u32 = 1024;
    const SAMPLES: usize = 256;
    let texture = timed("sampler texture 1024 + chain", || {
        let chain =
            MipChain::generate(procedural::wood_crate(SIZE).expect("texture"), ColorSpace::Srgb).expect("chain");
        Texture2d::from_mip_chain(&chain, ColorSpace::Srgb).expect("texture")
    });
    assert_eq!(texture.levels.len(), 11);
    let mut random = SplitMix64::new(3);
    let uvs: Vec<[f32; 2]> = (0..SAMPLES).map(|_| [random.range_f32(0.0, 1.0), random.range_f32(0.0, 1.0)]).collect();
    let texel = 1.0 / SIZE as f32;
    // Isotropic footprint of 3 texels: LOD log2(3) = 1.58, between levels 1 and 2.
    let isotropic = Lod::Gradients { ddx: [3.0 * texel, 0.0], ddy: [0.0, 3.0 * texel] };
    // 48 x 2.5 texels: ratio 19.2, capped at 16, so 16 steps at LOD log2(48 / 16) = 1.58.
    let anisotropic = Lod::Gradients { ddx: [48.0 * texel, 0.0], ddy: [0.0, 2.5 * texel] };
    let desc = |filter| SamplerDesc { filter, max_anisotropy: 16, ..SamplerDesc::default() };
    let cases = [
        ("point", desc(Filter::MinMagMipPoint), isotropic, 1usize),
        ("trilinear", desc(Filter::MinMagMipLinear), isotropic, 8),
        ("anisotropic_16x", desc(Filter::Anisotropic), anisotropic, 16 * 8),
    ];
    for (name, desc, lod, taps) in &cases {
        let report = sample(&texture, desc, uvs[0], *lod, 0.0).expect("samples").report;
        assert_eq!(report.taps.len(), *taps, "{name}: taps");
        if *name == "anisotropic_16x" {
            assert_eq!(report.anisotropic_steps, 16);
        }
    }
    let mut group = c.benchmark_group("sampler");
    quick(&mut group, 30, 3.0);
    group.throughput(Throughput::Elements(SAMPLES as u64));
    for (name, desc, lod, _) in &cases {
        group.bench_function(*name, |b| {
            b.iter(|| {
                for &uv in &uvs {
                    let result = sample(black_box(&texture), desc, black_box(uv), *lod, 0.0).expect("samples");
                    black_box(result.color);
                }
            })
        });
    }
    group.finish();
}

fn waves(c: &mut Criterion) {
    let mut group = c.benchmark_group("waves");
    quick(&mut group, 30, 2.0);
    for size in [128u32, 200] {
        let mut moving = Waves::new(WaveParams { rows: size, columns: size, ..WaveParams::default() }, 7);
        // Start from moving water: 30 s in, so the first waves have crossed
        // the whole grid (the wavefronts' tails are subnormal floats before).
        for update in 1..=1800 {
            moving.update(1.0 / 60.0, true);
            if update == 300 || update == 1800 {
                let subnormal = (0..size)
                    .flat_map(|i| (0..size).map(move |j| (i, j)))
                    .filter(|&(i, j)| moving.height(i, j).is_subnormal())
                    .count();
                eprintln!("setup: waves {size}x{size} after {} s: {subnormal} subnormal heights", update / 60);
            }
        }
        // Every step starts from that state: stepping one grid thousands of
        // times without disturbances damps the heights into subnormal floats,
        // which are several times slower and not what the scene computes.
        group.throughput(Throughput::Elements(u64::from(size * size)));
        group.bench_function(format!("step_{size}x{size}"), |b| {
            b.iter_batched(
                || moving.clone(),
                |mut waves| {
                    waves.step();
                    waves
                },
                BatchSize::PerIteration,
            )
        });
    }
    group.finish();
}

fn mesh(c: &mut Criterion) {
    let mut group = c.benchmark_group("mesh");
    quick(&mut group, 30, 2.0);
    // The Hills land as the scene builds it: 160 x 160 units, 50 x 50 vertices.
    group.throughput(Throughput::Elements(50 * 50));
    group.bench_function("hills_160x160_50x50", |b| b.iter(|| create_hills(160.0, 160.0, black_box(50), 50)));
    // A flat grid of 160 x 160 vertices.
    group.throughput(Throughput::Elements(160 * 160));
    group.bench_function("grid_160x160", |b| b.iter(|| create_grid(160.0, 160.0, black_box(160), 160)));
    // The Shapes scene's sphere: radius 0.5, 20 slices, 20 stacks.
    let vertices = create_sphere(0.5, 20, 20).vertices.len() as u64;
    group.throughput(Throughput::Elements(vertices));
    group.bench_function("sphere_20x20", |b| b.iter(|| create_sphere(0.5, black_box(20), 20)));
    group.finish();
}

/// A 4096 x 4096 BC7 file with all 13 levels, from our encoder's 1024 chain:
/// level 0 tiles the 1024 level 4 x 4, level 1 tiles it 2 x 2, levels 2..
/// are the 1024 chain itself.
fn bc7_4096_file() -> Vec<u8> {
    let image = procedural::wood_crate(1024).expect("texture");
    let bytes = encode_dds(&[image], &options(EncodeFormat::Bc7, true, true, HeaderKind::Dx10)).expect("encodes");
    let small = DdsFile::parse_owned(bytes, &DdsLimits::default()).expect("parses");
    let level0 = small.surface_bytes(0, 0, 0).expect("level 0");
    let row_bytes = 256 * 16;
    let tile = |times: usize| -> Vec<u8> {
        let mut out = Vec::with_capacity(level0.len() * times * times);
        for _ in 0..times {
            for row in level0.chunks_exact(row_bytes) {
                for _ in 0..times {
                    out.extend_from_slice(row);
                }
            }
        }
        out
    };
    let (l0, l1) = (tile(4), tile(2));
    let mut levels: Vec<&[u8]> = vec![&l0, &l1];
    for mip in 0..small.mip_levels() {
        levels.push(small.surface_bytes(0, 0, mip).expect("level"));
    }
    dx10_file(4096, 4096, CrateDxgi::BC7_UNORM_SRGB, &levels)
}

fn open_bc7_4096(c: &mut Criterion) {
    let bytes = timed("BC7 4096 file", bc7_4096_file);
    let limits = DdsLimits::default();
    let file = DdsFile::parse(&bytes, &limits).expect("parses");
    assert_eq!((file.width(), file.mip_levels()), (4096, 13));
    let mut group = c.benchmark_group("open_bc7_4096");
    quick(&mut group, 10, 5.0);
    group.sampling_mode(SamplingMode::Flat);
    group.throughput(Throughput::Elements(4096 * 4096));
    group.bench_function("parse_and_decode_level0", |b| {
        b.iter(|| {
            let file = DdsFile::parse(black_box(&bytes), &limits).expect("parses");
            file.decode(0, 0, 0, 0).expect("decodes")
        })
    });
    // Parsing copies the file's bytes: its rate is the file's size.
    group.throughput(Throughput::Bytes(bytes.len() as u64));
    group.bench_function("parse_only", |b| b.iter(|| DdsFile::parse(black_box(&bytes), &limits)));
    group.finish();
}

criterion_group!(benches, dds_parse, bc_decode, mip_generate, sampler, waves, mesh, open_bc7_4096);
criterion_main!(benches);
