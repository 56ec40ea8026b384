//! How eframe creates the wgpu device: WebGPU first, then WebGL2 (or the
//! native backends), with the optional features Texel Lab wants.

use std::sync::Arc;

/// Backends to try, best first. On the web egui-wgpu drops WebGPU when
/// `navigator.gpu` is missing or gives no adapter, leaving WebGL2.
pub fn backends() -> wgpu::Backends {
    if cfg!(target_arch = "wasm32") {
        wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL
    } else {
        wgpu::Backends::PRIMARY | wgpu::Backends::GL
    }
}

pub fn wgpu_configuration() -> egui_wgpu::WgpuConfiguration {
    let mut create = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    create.instance_descriptor.backends = wgpu::Backends::from_env().unwrap_or_else(backends);
    // egui-wgpu's default descriptor asks for no optional features; ours asks
    // for BC (and natively border clamp and timestamps) where they exist.
    create.device_descriptor = Arc::new(texel_render::context::device_descriptor);
    egui_wgpu::WgpuConfiguration { wgpu_setup: create.into(), ..Default::default() }
}

/// egui's wgpu renderer on a headless device (no window): what
/// `texel bench --ui` and the whole-app tests run the app on. `adapter`
/// picks one by part of its name or backend.
#[cfg(not(target_arch = "wasm32"))]
pub fn headless_render_state(
    adapter: Option<&str>,
) -> Result<(egui_wgpu::RenderState, texel_render::GpuContext), texel_render::RenderError> {
    let (instance, adapter, gpu) = pollster::block_on(texel_render::GpuContext::headless_with_adapter(adapter))?;
    let target_format = wgpu::TextureFormat::Rgba8UnormSrgb;
    let renderer = egui_wgpu::Renderer::new(&gpu.device, target_format, egui_wgpu::RendererOptions::default());
    let render_state = egui_wgpu::RenderState {
        adapter: adapter.clone(),
        available_adapters: vec![adapter],
        instance,
        device: gpu.device.clone(),
        queue: gpu.queue.clone(),
        target_format,
        renderer: Arc::new(egui::mutex::RwLock::new(renderer)),
    };
    Ok((render_state, gpu))
}
