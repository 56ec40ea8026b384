//! Render to texture (the lecture's "texture resources" slide): one
//! texture with two views. A first pass draws the book's Crate, from the
//! book's camera, into a 512 x 512 texture through its render-target view;
//! the box on screen then samples that texture through a shader resource
//! view. wgpu orders the two uses itself; D3D12 needs the resource barrier
//! the code panel shows (RENDER_TARGET to PIXEL_SHADER_RESOURCE).

use glam::Mat4;
use texel_core::camera::OrbitCamera;
use texel_core::geometry::create_subdivided_box;
use texel_core::state::LitView;
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::lit::GpuMesh;
use texel_render::lit_world::{LitWorld, WorldFrame, WorldMaterial, WorldObject};
use texel_render::material_texture::TextureSource;
use texel_render::sampling::SampledTexture;
use texel_render::target::{DISPLAY_FORMAT, DisplayBlit, RenderTarget};

/// The texture's side, in texels (the book's RTT demos use the window's size; a square keeps it simple).
pub const SIDE: u32 = 512;

/// What the code panel says of the texture: 512 x 512, one level, drawn
/// into; read as R8G8B8A8_UNORM (the book's back-buffer format), or through
/// an `_SRGB` view with the sRGB-correct switch.
pub fn facts(srgb: bool) -> texel_core::lecture::code_path::TextureFacts {
    let format = if srgb { wgpu::TextureFormat::Rgba8UnormSrgb } else { DISPLAY_FORMAT };
    texel_core::lecture::code_path::TextureFacts {
        name: "rendered_texture".to_owned(),
        dxgi_format: texel_render::sampling::dxgi_name(format),
        wgpu_format: format!("{format:?}"),
        width: SIDE,
        height: SIDE,
        mip_levels: 1,
        heap_index: texel_core::lecture::code_path::OFFSCREEN_SLOT,
        heap_size: 2,
        dimension: texel_core::lecture::code_path::SrvDimension::Texture2D,
        shown_layer: 0,
        view: Default::default(),
    }
}

/// The first pass's world and the texture it draws into.
pub struct RenderedTexture {
    world: LitWorld,
    target: RenderTarget,
    /// Only where the device lacks view formats: the UNORM copy of the sRGB target.
    blit: Option<DisplayBlit>,
    /// The texture read as stored bytes (the book's R8G8B8A8_UNORM) and as sRGB (the sRGB-correct switch).
    unorm: SampledTexture,
    srgb: SampledTexture,
}

impl RenderedTexture {
    pub fn new(gpu: &GpuContext, wood: TextureSource) -> Result<Self, RenderError> {
        let scene = super::super::ID;
        let world = LitWorld::new(
            gpu,
            scene,
            vec![GpuMesh::new(
                gpu,
                &texel_render::gpu::label(scene, "rendered_box"),
                &create_subdivided_box(1.0, 1.0, 1.0, 3),
            )],
            vec![WorldMaterial { name: "wood_crate", texture: wood, normal_map: None }],
            vec![WorldObject { name: "box", mesh: 0, material: 0, world_from_object: Mat4::IDENTITY }],
        );
        let blit = (!gpu.caps.view_formats).then(|| DisplayBlit::new(gpu));
        let target = RenderTarget::new(gpu, SIDE, SIDE, blit.as_ref())?;
        let label = texel_render::gpu::label(scene, "rendered_texture");
        let srgb = SampledTexture::from_view(target.color_view().clone(), target.color_texture(), &label);
        let mut unorm = SampledTexture { format: DISPLAY_FORMAT, ..srgb.clone() };
        unorm.view = target.display_view().clone();
        Ok(Self { world, target, blit, unorm, srgb })
    }

    /// The texture as the box samples it in `view`'s colour space.
    pub fn source(&self, view: &LitView) -> TextureSource {
        TextureSource::Stored(if view.colour_space.is_srgb() { self.srgb.clone() } else { self.unorm.clone() })
    }

    /// The first pass: the book's Crate, from the book's camera, with the
    /// screen's sampler, lights and colour space, into the texture.
    pub fn draw(&mut self, gpu: &GpuContext, encoder: &mut wgpu::CommandEncoder, view: &LitView, time: f32) {
        let first = LitView { camera: OrbitCamera::default(), split_view: false, ..view.clone() };
        drop(self.world.render(gpu, encoder, &self.target, &WorldFrame::new(&first, time)));
        self.target.update_display(encoder, self.blit.as_ref());
    }
}
