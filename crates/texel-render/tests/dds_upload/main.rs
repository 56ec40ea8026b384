//! DDS uploads on a real wgpu device (lavapipe by default; `TEXEL_ADAPTER`
//! picks another): every surface of every mip of generated files is read
//! back and compared with the file. The native path must hold the file's
//! bytes (for BC, the blocks themselves: a copy of a BC texture returns
//! blocks), the CPU path exactly what `DdsFile::decode` gives; where compute
//! shaders exist, the GPU's own decode of the native BC upload is compared
//! with `DdsFile::decode` too. `TEXEL_ADAPTER=gl` runs on wgpu's GL backend
//! (WebGL2 limits), which cannot read compressed or cube textures back and
//! has no compute shaders: those checks say so and are skipped there.
//! `TEXEL_DDS_DEBUG=1` prints the texels where the GPU's decode differs most.

use texel_core::RgbaImage;
use texel_core::dds::{DdsFile, DdsLimits, EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind, encode_dds};
use texel_render::GpuContext;
use texel_render::dds_upload::{CpuReason, DdsUploadError, UploadOptions, UploadPath, upload_dds, upload_dds_with};

mod readback;

use readback::{check_gpu_decode, check_texels};

fn gpu() -> GpuContext {
    texel_render::testing::gpu("the DDS upload tests")
}

/// Deterministic noise, so the encoders get something with detail.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u8 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 24) as u8
    }
    fn bytes(&mut self, n: usize) -> Vec<u8> {
        (0..n).map(|_| self.next()).collect()
    }
}

/// A smooth gradient with noise and a varying alpha.
fn image(width: u32, height: u32, seed: u64) -> RgbaImage {
    let mut rng = Rng(seed | 1);
    let mut pixels = Vec::with_capacity((width * height * 4) as usize);
    for y in 0..height {
        for x in 0..width {
            let noise = rng.next() / 8;
            pixels.extend_from_slice(&[
                ((x * 255) / width.max(1)) as u8 ^ noise,
                ((y * 255) / height.max(1)) as u8,
                (seed as u8).wrapping_mul(37).wrapping_add(noise),
                255u32.saturating_sub((x + y) * 2) as u8,
            ]);
        }
    }
    RgbaImage::from_pixels(width, height, pixels).expect("image")
}

fn encode(layers: &[RgbaImage], format: EncodeFormat, srgb: bool, header: HeaderKind, cube: bool) -> DdsFile {
    let options = EncodeOptions { format, srgb, mips: true, header, cube, quality: EncodeQuality::Fast };
    let bytes = encode_dds(layers, &options).expect("encode");
    DdsFile::parse_owned(bytes, &DdsLimits::default()).expect("our own file parses")
}

/// A DX10 file made by hand (the writer has no volumes or BC6H): `dimension`
/// 3 = TEXTURE2D, 4 = TEXTURE3D.
fn hand_made(dxgi: u32, dimension: u32, (width, height, depth): (u32, u32, u32), mips: u32, data: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(148 + data.len());
    let mut put = |v: u32| out.extend_from_slice(&v.to_le_bytes());
    let volume = dimension == 4;
    put(u32::from_le_bytes(*b"DDS "));
    put(124);
    // CAPS | HEIGHT | WIDTH | PIXELFORMAT | MIPMAPCOUNT (| DEPTH)
    put(0x1 | 0x2 | 0x4 | 0x1000 | 0x20000 | if volume { 0x80_0000 } else { 0 });
    put(height);
    put(width);
    put(0);
    put(if volume { depth } else { 0 });
    put(mips);
    for _ in 0..11 {
        put(0);
    }
    put(32); // pixel format size
    put(0x4); // FOURCC
    put(u32::from_le_bytes(*b"DX10"));
    for _ in 0..5 {
        put(0);
    }
    put(0x1000 | 0x8 | 0x40_0000); // TEXTURE | COMPLEX | MIPMAP
    put(if volume { 0x20_0000 } else { 0 });
    for _ in 0..3 {
        put(0);
    }
    put(dxgi);
    put(dimension);
    put(0);
    put(1);
    put(0);
    out.extend_from_slice(data);
    out
}

/// Bytes of a whole mip chain of `(w, h, d)` with `block` (w, h, bytes).
fn chain_bytes((width, height, depth): (u32, u32, u32), mips: u32, block: (u32, u32, u32)) -> usize {
    (0..mips)
        .map(|m| {
            let (w, h, d) = ((width >> m).max(1), (height >> m).max(1), (depth >> m).max(1));
            (w.div_ceil(block.0) * h.div_ceil(block.1) * block.2 * d) as usize
        })
        .sum()
}

/// Uploads natively (expecting `native`, or the no-BC fallback on devices
/// without BC) and forced through the CPU, and checks both.
fn check(gpu: &GpuContext, dds: &DdsFile, what: &str, native: UploadPath, dimension: wgpu::TextureViewDimension) {
    let up = upload_dds(gpu, &format!("texel_render::dds_upload::test::{what}"), dds).expect("upload");
    let expected = match native {
        UploadPath::NativeBc { .. } if !gpu.caps.texture_compression_bc => {
            eprintln!("{what}: this device has no BC support; checking the CPU fallback instead");
            UploadPath::CpuDecoded { format: up.path.format(), reason: CpuReason::NoBcSupport }
        }
        UploadPath::NativeBc { .. }
            if dds.is_volume() && !gpu.device.features().contains(wgpu::Features::TEXTURE_COMPRESSION_BC_SLICED_3D) =>
        {
            eprintln!("{what}: this device has no BC volumes; checking the CPU fallback instead");
            UploadPath::CpuDecoded { format: up.path.format(), reason: CpuReason::NoBcVolumes }
        }
        other => other,
    };
    assert_eq!(up.path, expected, "{what}: {}", up.describe());
    assert_eq!(up.dimension, dimension, "{what}");
    assert_eq!(up.mips, dds.mip_levels(), "{what}");
    println!("{what}: {}", up.describe());
    // The views the viewer makes must be valid too.
    drop(up.view());
    drop(up.surface_view(0, 0, dds.mip_levels() - 1));
    check_texels(gpu, dds, &up, what);
    // GL has no texture views: a 2D view of a layered texture cannot be bound there.
    if !dds.is_volume() && (up.layers == 1 || gpu.caps.backend != wgpu::Backend::Gl) {
        check_gpu_decode(gpu, dds, &up, what);
    }

    let forced =
        upload_dds_with(gpu, "texel_render::dds_upload::test::forced", dds, &UploadOptions { force_cpu_decode: true })
            .expect("forced upload");
    assert!(matches!(forced.path, UploadPath::CpuDecoded { reason: CpuReason::Forced, .. }), "{what}");
    assert_eq!(forced.dimension, dimension, "{what}");
    check_texels(gpu, dds, &forced, &format!("{what} (CPU)"));
}

use wgpu::TextureFormat as F;
use wgpu::TextureViewDimension as V;

#[test]
fn bc_files_upload_as_blocks_and_decode_the_same_on_the_cpu() {
    let gpu = gpu();
    println!(
        "adapter: {} ({}), BC: {}",
        gpu.caps.adapter_name,
        gpu.caps.backend_label(),
        gpu.caps.texture_compression_bc
    );
    let bc1 = encode(&[image(64, 64, 1)], EncodeFormat::Bc1, true, HeaderKind::Dx10, false);
    check(&gpu, &bc1, "bc1-srgb", UploadPath::NativeBc { format: F::Bc1RgbaUnormSrgb }, V::D2);
    let bc3 = encode(&[image(64, 32, 2)], EncodeFormat::Bc3, false, HeaderKind::Legacy, false);
    check(&gpu, &bc3, "bc3-legacy", UploadPath::NativeBc { format: F::Bc3RgbaUnorm }, V::D2);
    let bc7 = encode(&[image(32, 32, 3)], EncodeFormat::Bc7, true, HeaderKind::Dx10, false);
    check(&gpu, &bc7, "bc7-srgb", UploadPath::NativeBc { format: F::Bc7RgbaUnormSrgb }, V::D2);
    let bc5 = encode(&[image(16, 16, 4)], EncodeFormat::Bc5, false, HeaderKind::Dx10, false);
    check(&gpu, &bc5, "bc5", UploadPath::NativeBc { format: F::Bc5RgUnorm }, V::D2);

    // BC6H: random blocks are as good as any (every bit pattern decodes), and
    // 16 x 8 takes the chain down through 2 x 1 and 1 x 1 partial blocks.
    let mips = 5;
    let data = Rng(6).bytes(chain_bytes((16, 8, 1), mips, (4, 4, 16)));
    let bc6 = DdsFile::parse_owned(hand_made(95, 3, (16, 8, 1), mips, &data), &DdsLimits::default()).expect("bc6h");
    check(&gpu, &bc6, "bc6h", UploadPath::NativeBc { format: F::Bc6hRgbUfloat }, V::D2);
}

#[test]
fn cubes_arrays_and_volumes_keep_their_shape() {
    let gpu = gpu();
    let faces: Vec<RgbaImage> = (0..6).map(|face| image(32, 32, 10 + face)).collect();
    let cube = encode(&faces, EncodeFormat::Bc1, true, HeaderKind::Legacy, true);
    check(&gpu, &cube, "cube-bc1-legacy", UploadPath::NativeBc { format: F::Bc1RgbaUnorm }, V::Cube);

    let two_cubes: Vec<RgbaImage> = (0..12).map(|face| image(16, 16, 20 + face)).collect();
    let cube_array = encode(&two_cubes, EncodeFormat::Rgba8, true, HeaderKind::Dx10, true);
    // wgpu's GL backend has no cube arrays to give (WebGL2): a plain array there.
    let cube_array_dimension = if gpu.caps.backend == wgpu::Backend::Gl { V::D2Array } else { V::CubeArray };
    check(
        &gpu,
        &cube_array,
        "cube-array-rgba8",
        UploadPath::Native { format: F::Rgba8UnormSrgb },
        cube_array_dimension,
    );

    let layers: Vec<RgbaImage> = (0..3).map(|layer| image(16, 16, 40 + layer)).collect();
    let array = encode(&layers, EncodeFormat::Bc3, false, HeaderKind::Dx10, false);
    check(&gpu, &array, "array-bc3", UploadPath::NativeBc { format: F::Bc3RgbaUnorm }, V::D2Array);
    let up = upload_dds(&gpu, "texel_render::dds_upload::test::array", &array).expect("upload");
    assert_eq!((up.layers, up.faces), (3, 1));

    // The writer has no volumes: an RGBA8 and a BC1 one made by hand.
    let size = (8, 4, 4);
    let data = Rng(7).bytes(chain_bytes(size, 4, (1, 1, 4)));
    let volume = DdsFile::parse_owned(hand_made(28, 4, size, 4, &data), &DdsLimits::default()).expect("volume");
    assert!(volume.is_volume());
    check(&gpu, &volume, "volume-rgba8", UploadPath::Native { format: F::Rgba8Unorm }, V::D3);

    let size = (8, 8, 4);
    let data = Rng(8).bytes(chain_bytes(size, 4, (4, 4, 8)));
    let bc_volume = DdsFile::parse_owned(hand_made(71, 4, size, 4, &data), &DdsLimits::default()).expect("bc volume");
    check(&gpu, &bc_volume, "volume-bc1", UploadPath::NativeBc { format: F::Bc1RgbaUnorm }, V::D3);
}

#[test]
fn uncompressed_and_fallback_paths() {
    let gpu = gpu();
    let rgba8 = encode(&[image(20, 12, 50)], EncodeFormat::Rgba8, false, HeaderKind::Dx10, false);
    check(&gpu, &rgba8, "rgba8", UploadPath::Native { format: F::Rgba8Unorm }, V::D2);
    let bgra8 = encode(&[image(16, 16, 51)], EncodeFormat::Bgra8, false, HeaderKind::Legacy, false);
    let bgra_path = if gpu.caps.backend == wgpu::Backend::Gl {
        UploadPath::CpuDecoded { format: F::Rgba8Unorm, reason: CpuReason::NoBgraOnGl }
    } else {
        UploadPath::Native { format: F::Bgra8Unorm }
    };
    check(&gpu, &bgra8, "bgra8-legacy", bgra_path, V::D2);

    // RGBA16F as stored.
    let mips = 3;
    let data = Rng(9).bytes(chain_bytes((8, 4, 1), mips, (1, 1, 8)));
    // Random halves include NaNs, whose bits the GPU may canonicalise; keep them finite.
    let data: Vec<u8> = data.chunks_exact(2).flat_map(|h| [h[0], h[1] & 0x3b]).collect();
    let rgba16f =
        DdsFile::parse_owned(hand_made(10, 3, (8, 4, 1), mips, &data), &DdsLimits::default()).expect("rgba16f");
    check(&gpu, &rgba16f, "rgba16f", UploadPath::Native { format: F::Rgba16Float }, V::D2);

    // BC1 at 30 x 18: WebGPU refuses BC textures that are not whole blocks.
    let odd = encode(&[image(30, 18, 52)], EncodeFormat::Bc1, true, HeaderKind::Dx10, false);
    let up = upload_dds(&gpu, "texel_render::dds_upload::test::odd", &odd).expect("upload");
    let reason = if gpu.caps.texture_compression_bc {
        CpuReason::NotBlockAligned { width: 30, height: 18 }
    } else {
        CpuReason::NoBcSupport
    };
    assert_eq!(up.path, UploadPath::CpuDecoded { format: F::Rgba8UnormSrgb, reason });
    assert!(up.describe().starts_with("BC1_UNORM_SRGB decoded on the CPU to RGBA8 sRGB because"), "{}", up.describe());
    check_texels(&gpu, &odd, &up, "bc1-30x18");
}

#[test]
fn too_large_for_the_device_is_refused_with_a_clear_error() {
    let gpu = gpu();
    let width = gpu.caps.max_texture_side + 1;
    let data = vec![0u8; width as usize * 4];
    let dds = DdsFile::parse_owned(hand_made(28, 3, (width, 1, 1), 1, &data), &DdsLimits::default()).expect("parses");
    let err = upload_dds(&gpu, "texel_render::dds_upload::test::large", &dds).expect_err("refused");
    assert!(matches!(err, DdsUploadError::TooLarge { .. }), "{err:?}");
    let text = err.to_string();
    assert!(text.contains(&format!("{width} x 1")) && text.contains("larger than this device allows"), "{text}");
    assert!(gpu.errors.take().is_empty());
}

#[test]
fn descriptions_say_which_path_was_taken() {
    let gpu = gpu();
    let bc7 = encode(&[image(8, 8, 60)], EncodeFormat::Bc7, false, HeaderKind::Dx10, false);
    let up = upload_dds(&gpu, "texel_render::dds_upload::test::describe", &bc7).expect("upload");
    if gpu.caps.texture_compression_bc {
        assert_eq!(up.describe(), "BC7_UNORM uploaded natively");
    } else {
        assert_eq!(up.describe(), "BC7_UNORM decoded on the CPU to RGBA8 because this device has no BC support");
    }
    let forced = upload_dds_with(
        &gpu,
        "texel_render::dds_upload::test::describe",
        &bc7,
        &UploadOptions { force_cpu_decode: true },
    )
    .expect("upload");
    assert_eq!(forced.describe(), "BC7_UNORM decoded on the CPU to RGBA8 because the CPU path was asked for");
    assert_eq!(CpuReason::NoBcSupport.text(), "because this device has no BC support");
}
