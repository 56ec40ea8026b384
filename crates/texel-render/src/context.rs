//! The wgpu device, what it was granted, and its error handlers.

use crate::error::RenderError;
use std::sync::{Arc, Mutex};

/// Largest target side we ask for: 8K covers any display and any slide
/// figure, and every WebGPU / WebGL2 device supports at least this.
const MAX_TARGET_SIDE: u32 = 8192;

/// What the device can do, read once at creation; the rest of the code asks
/// this instead of the adapter.
#[derive(Clone, Debug)]
pub struct Capabilities {
    pub backend: wgpu::Backend,
    pub adapter_name: String,
    pub driver: String,
    pub device_type: wgpu::DeviceType,
    /// The optional features the device was created with.
    pub features: wgpu::Features,
    pub texture_compression_bc: bool,
    /// Native `ClampToBorder`: only a cross-check; the shaders emulate BORDER everywhere.
    pub clamp_to_border: bool,
    pub timestamp_query: bool,
    /// Can an sRGB texture be viewed as Unorm (WebGL2 cannot)?
    pub view_formats: bool,
    pub anisotropic_filtering: bool,
    pub max_texture_side: u32,
}

impl Capabilities {
    pub fn new(
        adapter_info: &wgpu::AdapterInfo,
        device: &wgpu::Device,
        downlevel: &wgpu::DownlevelCapabilities,
    ) -> Self {
        let features = device.features();
        Self {
            backend: adapter_info.backend,
            adapter_name: adapter_info.name.clone(),
            driver: format!("{} {}", adapter_info.driver, adapter_info.driver_info).trim().to_owned(),
            device_type: adapter_info.device_type,
            features,
            texture_compression_bc: features.contains(wgpu::Features::TEXTURE_COMPRESSION_BC),
            clamp_to_border: features.contains(wgpu::Features::ADDRESS_MODE_CLAMP_TO_BORDER),
            timestamp_query: features.contains(wgpu::Features::TIMESTAMP_QUERY),
            view_formats: downlevel.flags.contains(wgpu::DownlevelFlags::VIEW_FORMATS),
            anisotropic_filtering: downlevel.flags.contains(wgpu::DownlevelFlags::ANISOTROPIC_FILTERING),
            max_texture_side: device.limits().max_texture_dimension_2d,
        }
    }

    /// The adapter's name; browsers often hide it, so say so rather than show nothing.
    pub fn adapter_label(&self) -> String {
        match (self.adapter_name.trim(), self.device_type) {
            ("", wgpu::DeviceType::Cpu) => "software adapter (name hidden by the browser)".to_owned(),
            ("", _) => "adapter name hidden by the browser".to_owned(),
            (name, _) => name.to_owned(),
        }
    }

    /// "WebGPU", "WebGL2", "Vulkan", ... as the status line shows it.
    pub fn backend_label(&self) -> &'static str {
        match self.backend {
            wgpu::Backend::BrowserWebGpu => "WebGPU",
            wgpu::Backend::Gl if cfg!(target_arch = "wasm32") => "WebGL2",
            wgpu::Backend::Gl => "OpenGL",
            wgpu::Backend::Vulkan => "Vulkan",
            wgpu::Backend::Metal => "Metal",
            wgpu::Backend::Dx12 => "D3D12",
            wgpu::Backend::Noop => "none",
        }
    }
}

/// The optional features Texel Lab asks for, where the adapter has them.
pub fn wanted_features(adapter: &wgpu::Adapter) -> wgpu::Features {
    // Timestamps on WebGPU too, where the browser grants `timestamp-query` (the overlay's GPU time).
    let mut wanted = wgpu::Features::TEXTURE_COMPRESSION_BC | wgpu::Features::TIMESTAMP_QUERY;
    if !cfg!(target_arch = "wasm32") {
        wanted |= wgpu::Features::ADDRESS_MODE_CLAMP_TO_BORDER;
    }
    adapter.features() & wanted
}

/// The device descriptor for an adapter: used by the app (through egui-wgpu)
/// and by the headless path, so both get the same device.
pub fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    let base = if adapter.get_info().backend == wgpu::Backend::Gl {
        wgpu::Limits::downlevel_webgl2_defaults()
    } else {
        wgpu::Limits::default()
    };
    let adapter_limits = adapter.limits();
    wgpu::DeviceDescriptor {
        label: Some("texel_render::device"),
        required_features: wanted_features(adapter),
        required_limits: wgpu::Limits {
            max_texture_dimension_2d: MAX_TARGET_SIDE.min(adapter_limits.max_texture_dimension_2d),
            ..base.using_resolution(adapter_limits)
        },
        ..Default::default()
    }
}

/// Errors the device reported outside any error scope. wgpu's default
/// handler panics; ours logs and keeps them for the UI and the tests.
#[derive(Clone, Default)]
pub struct ErrorLog {
    messages: Arc<Mutex<Vec<String>>>,
    lost: Arc<Mutex<Option<String>>>,
    /// Called when the device is lost (the app asks for a frame so it notices at once).
    wake: Arc<Mutex<Option<LostHook>>>,
}

type LostHook = Box<dyn Fn() + Send + Sync>;

impl std::fmt::Debug for ErrorLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ErrorLog").field("messages", &self.messages).field("lost", &self.lost).finish_non_exhaustive()
    }
}

impl ErrorLog {
    /// `wake` runs when the device is lost: a UI that draws only on input learns of it at once.
    pub fn on_lost(&self, wake: impl Fn() + Send + Sync + 'static) {
        if let Ok(mut slot) = self.wake.lock() {
            *slot = Some(Box::new(wake));
        }
    }

    pub fn take(&self) -> Vec<String> {
        self.messages.lock().map(|mut m| std::mem::take(&mut *m)).unwrap_or_default()
    }

    pub fn device_lost(&self) -> Option<String> {
        self.lost.lock().ok().and_then(|l| l.clone())
    }

    fn push(&self, message: String) {
        if let Ok(mut messages) = self.messages.lock() {
            // Bounded: a broken frame repeats its error every frame.
            if messages.len() < 64 {
                messages.push(message);
            }
        }
    }
}

/// Installs the uncaptured-error and device-lost handlers on `device`.
pub fn install_error_handlers(device: &wgpu::Device) -> ErrorLog {
    let log = ErrorLog::default();
    let sink = log.clone();
    device.on_uncaptured_error(Arc::new(move |error: wgpu::Error| {
        log::error!("GPU error: {error}");
        sink.push(error.to_string());
    }));
    let lost = log.lost.clone();
    let wake = log.wake.clone();
    device.set_device_lost_callback(move |reason, message| {
        log::warn!("GPU device lost ({reason:?}): {message}");
        if let Ok(mut slot) = lost.lock() {
            *slot = Some(format!("{reason:?}: {message}"));
        }
        if let Ok(hook) = wake.lock()
            && let Some(hook) = hook.as_ref()
        {
            hook();
        }
    });
    log
}

/// A device and queue with what they can do.
#[derive(Clone, Debug)]
pub struct GpuContext {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub caps: Capabilities,
    pub errors: ErrorLog,
}

impl GpuContext {
    /// Wraps a device created elsewhere (eframe's) after [`device_descriptor`].
    pub fn from_parts(adapter: &wgpu::Adapter, device: wgpu::Device, queue: wgpu::Queue) -> Self {
        let caps = Capabilities::new(&adapter.get_info(), &device, &adapter.get_downlevel_capabilities());
        let errors = install_error_handlers(&device);
        Self { device, queue, caps, errors }
    }

    /// A device without a window, for the CLI and the tests.
    ///
    /// `filter` picks the adapter by a case-insensitive part of its name or
    /// backend (`llvmpipe`, `lavapipe`, `nvidia`, `vulkan`, `gl`); `None` takes
    /// the system's preferred adapter.
    pub async fn headless(filter: Option<&str>) -> Result<Self, RenderError> {
        Ok(Self::headless_with_adapter(filter).await?.2)
    }

    /// [`GpuContext::headless`], with the instance and adapter it came from
    /// (what egui's renderer is built on, for `texel bench --ui`).
    pub async fn headless_with_adapter(
        filter: Option<&str>,
    ) -> Result<(wgpu::Instance, wgpu::Adapter, Self), RenderError> {
        // Vulkan / Metal / D3D12 first; GL only when asked for or when nothing
        // else exists (probing EGL prints warnings on machines without a display).
        let wants_gl = filter.is_some_and(|f| f.eq_ignore_ascii_case("gl"));
        let mut adapters = Vec::new();
        let mut instance = None;
        for backends in [wgpu::Backends::PRIMARY, wgpu::Backends::GL] {
            if !adapters.is_empty() || (backends == wgpu::Backends::PRIMARY && wants_gl) {
                continue;
            }
            let candidate = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends: wgpu::Backends::from_env().unwrap_or(backends),
                flags: wgpu::InstanceFlags::from_build_config().with_env(),
                ..wgpu::InstanceDescriptor::new_without_display_handle()
            });
            adapters = candidate.enumerate_adapters(wgpu::Backends::all()).await;
            instance = Some(candidate);
        }
        let describe = |a: &wgpu::Adapter| {
            let info = a.get_info();
            format!("{} ({:?})", info.name, info.backend)
        };
        let available = if adapters.is_empty() {
            "none".to_owned()
        } else {
            adapters.iter().map(describe).collect::<Vec<_>>().join(", ")
        };
        let adapter = match filter {
            Some(wanted) => adapters.into_iter().find(|a| adapter_matches(&a.get_info(), wanted)),
            None => match &instance {
                Some(instance) => instance.request_adapter(&wgpu::RequestAdapterOptions::default()).await.ok(),
                None => None,
            },
        }
        .ok_or_else(|| RenderError::NoAdapter {
            filter: filter.map(|f| format!(" matching `{f}`")).unwrap_or_default(),
            available,
        })?;
        let (device, queue) = adapter.request_device(&device_descriptor(&adapter)).await?;
        let gpu = Self::from_parts(&adapter, device, queue);
        let instance = instance.ok_or_else(|| RenderError::NoAdapter {
            filter: filter.map(|f| format!(" matching `{f}`")).unwrap_or_default(),
            available: "none".to_owned(),
        })?;
        Ok((instance, adapter, gpu))
    }
}

fn adapter_matches(info: &wgpu::AdapterInfo, wanted: &str) -> bool {
    let wanted = wanted.to_lowercase();
    let name = info.name.to_lowercase();
    let backend = format!("{:?}", info.backend).to_lowercase();
    // Mesa's lavapipe reports itself as "llvmpipe"; accept the driver's common name too.
    let software_alias = wanted == "lavapipe" && info.device_type == wgpu::DeviceType::Cpu;
    name.contains(&wanted) || backend == wanted || software_alias
}
