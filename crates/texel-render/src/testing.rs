//! The one test helper for a GPU: every GPU test (goldens, sampler
//! exactness, DDS upload, the inspector, the CLI's) gets its device here.

use crate::context::GpuContext;

/// The adapter the tests use: `TEXEL_ADAPTER` (part of a name or a backend),
/// by default `llvmpipe`, the name lavapipe gives itself.
pub fn adapter_name() -> String {
    std::env::var("TEXEL_ADAPTER").unwrap_or_else(|_| "llvmpipe".to_owned())
}

/// A headless device on [`adapter_name`], or a panic that says what to
/// install: the rendering tests fail loudly, never skip, without a GPU.
/// `purpose` names the test in that message.
pub fn gpu(purpose: &str) -> GpuContext {
    let adapter = adapter_name();
    match pollster::block_on(GpuContext::headless(Some(&adapter))) {
        Ok(gpu) => gpu,
        Err(err) => panic!(
            "{purpose} needs the `{adapter}` wgpu adapter: {err}\n\
             Install lavapipe with `apt-get install mesa-vulkan-drivers libvulkan1` (or run `cargo xtask test`), \
             or set TEXEL_ADAPTER to another adapter's name"
        ),
    }
}
