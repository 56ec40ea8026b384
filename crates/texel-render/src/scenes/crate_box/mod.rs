//! The book's Crate demo (chapter 9): a lit unit box with a wood texture.

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::lit::{clear_color, GpuMesh, LitPipeline, UniformBuffer};
use crate::registry::SceneEntry;
use crate::sampler::SamplerCache;
use crate::scene::{FrameInfo, Scene};
use crate::target::RenderTarget;
use crate::uniforms::{MaterialUniform, ObjectUniform, PassUniform};
use glam::{Mat4, Vec3};
use std::collections::HashMap;
use texel_core::camera::OrbitCamera;
use texel_core::lighting::{three_point_rig, Material};
use texel_core::mesh::create_box;
use texel_core::mip::{ColorSpace, MipChain};
use texel_core::sampler::SamplerChoice;
use texel_core::state::CrateState;

const SHADER: &str = include_str!("shader.wgsl");
/// 512 texels a side: enough that point sampling shows single texels up
/// close, small enough to generate in a few milliseconds in the browser.
const CRATE_TEXTURE_SIZE: u32 = 512;

pub const ENTRY: SceneEntry = SceneEntry {
    name: "crate",
    title: "Crate",
    summary: "The book's Crate demo: a lit 1x1x1 box with a wood texture and its mip chain",
    create: |gpu| Ok(Box::new(CrateScene::new(gpu)?)),
    default_state: || serde_json::to_value(CrateState::default()).unwrap_or_default(),
    shader_source: || crate::shaders::lit(SHADER),
    golden_states: &[
        ("default", &[]),
        // The front face up close with the texture magnified ~10x: point shows
        // square texels, linear blends them (the lecture's magnification slide).
        ("point-magnified", &["sampler.filter=point", "texture_tiling=[0.08,0.08]", "camera.radius=1.2", "camera.phi=1.5708", "camera.theta=4.7124"]),
        ("linear-magnified", &["sampler.filter=linear", "texture_tiling=[0.08,0.08]", "camera.radius=1.2", "camera.phi=1.5708", "camera.theta=4.7124"]),
        ("tiled-clamp", &["texture_tiling=[3,3]", "sampler.address=clamp"]),
        ("tiled-wrap-linear", &["texture_tiling=[3,3]", "sampler.filter=linear"]),
    ],
};

pub struct CrateScene {
    state: CrateState,
    pipeline: LitPipeline,
    mesh: GpuMesh,
    pass: UniformBuffer<PassUniform>,
    object: UniformBuffer<ObjectUniform>,
    material: UniformBuffer<MaterialUniform>,
    pass_bind_group: wgpu::BindGroup,
    object_bind_group: wgpu::BindGroup,
    texture_view: wgpu::TextureView,
    samplers: SamplerCache,
    texture_bind_groups: HashMap<SamplerChoice, wgpu::BindGroup>,
}

impl CrateScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let state = CrateState::default();
        let pipeline = LitPipeline::new(gpu, "crate", SHADER);
        let mesh = GpuMesh::new(gpu, "texel_render::crate::box", &create_box(1.0, 1.0, 1.0));
        let pass = UniformBuffer::new(gpu, "texel_render::crate::pass", pass_uniform(&state, 1.0, 0.0));
        let object = UniformBuffer::new(gpu, "texel_render::crate::object", object_uniform(&state));
        let material = UniformBuffer::new(gpu, "texel_render::crate::material", MaterialUniform::new(&state.material, Mat4::IDENTITY));
        let pass_bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("texel_render::crate::pass_bind_group"),
            layout: &pipeline.pass_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: pass.buffer.as_entire_binding() }],
        });
        let object_bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("texel_render::crate::object_bind_group"),
            layout: &pipeline.object_layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: object.buffer.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: material.buffer.as_entire_binding() },
            ],
        });
        let chain = MipChain::generate(texel_core::procedural::wood_crate(CRATE_TEXTURE_SIZE)?, ColorSpace::Srgb)?;
        let texture = crate::texture::upload_mip_chain(gpu, "texel_render::crate::wood_crate", &chain, ColorSpace::Srgb);
        let texture_view = texture.create_view(&wgpu::TextureViewDescriptor {
            label: Some("texel_render::crate::wood_crate_view"),
            ..Default::default()
        });
        Ok(Self {
            state,
            pipeline,
            mesh,
            pass,
            object,
            material,
            pass_bind_group,
            object_bind_group,
            texture_view,
            samplers: SamplerCache::default(),
            texture_bind_groups: HashMap::new(),
        })
    }

    fn texture_bind_group(&mut self, gpu: &GpuContext) -> &wgpu::BindGroup {
        let choice = self.state.sampler;
        let (samplers, view, layout) = (&mut self.samplers, &self.texture_view, &self.pipeline.texture_layout);
        self.texture_bind_groups.entry(choice).or_insert_with(|| {
            gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("texel_render::crate::texture_bind_group"),
                layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(view) },
                    wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(samplers.get(gpu, choice)) },
                ],
            })
        })
    }
}

fn pass_uniform(state: &CrateState, aspect: f32, time: f32) -> PassUniform {
    let camera: &OrbitCamera = &state.camera;
    PassUniform::new(camera.clip_from_world(aspect), camera.eye(), time, &three_point_rig(state.light_strengths))
}

fn object_uniform(state: &CrateState) -> ObjectUniform {
    let [u, v] = state.texture_tiling;
    ObjectUniform {
        world_from_object: Mat4::IDENTITY.to_cols_array_2d(),
        tex_transform: Mat4::from_scale(Vec3::new(u, v, 1.0)).to_cols_array_2d(),
    }
}

impl Scene for CrateScene {
    fn state_json(&self) -> serde_json::Value {
        serde_json::to_value(&self.state).unwrap_or_default()
    }

    fn set_state_json(&mut self, state: serde_json::Value) -> Result<(), RenderError> {
        let mut state: CrateState = serde_json::from_value(state).map_err(texel_core::state::StateError::from)?;
        state.camera.clamp();
        self.state = state;
        Ok(())
    }

    fn camera_mut(&mut self) -> Option<&mut OrbitCamera> {
        Some(&mut self.state.camera)
    }

    fn sampler_mut(&mut self) -> Option<&mut SamplerChoice> {
        Some(&mut self.state.sampler)
    }

    fn material_mut(&mut self) -> Option<&mut Material> {
        Some(&mut self.state.material)
    }

    fn light_strengths_mut(&mut self) -> Option<&mut [f32; 3]> {
        Some(&mut self.state.light_strengths)
    }

    fn texture_tiling_mut(&mut self) -> Option<&mut [f32; 2]> {
        Some(&mut self.state.texture_tiling)
    }

    fn reset(&mut self) {
        self.state = CrateState::default();
    }

    fn render(&mut self, gpu: &GpuContext, encoder: &mut wgpu::CommandEncoder, target: &RenderTarget, frame: FrameInfo) {
        self.pass.set(gpu, pass_uniform(&self.state, target.aspect(), frame.time));
        self.object.set(gpu, object_uniform(&self.state));
        self.material.set(gpu, MaterialUniform::new(&self.state.material, Mat4::IDENTITY));
        self.texture_bind_group(gpu);
        let texture_bind_group = &self.texture_bind_groups[&self.state.sampler];
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("texel_render::crate::pass"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target.color_view(),
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear_color()), store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: target.depth_view(),
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.pipeline.pipeline);
        pass.set_bind_group(0, &self.pass_bind_group, &[]);
        pass.set_bind_group(1, &self.object_bind_group, &[]);
        pass.set_bind_group(2, texture_bind_group, &[]);
        self.mesh.draw(&mut pass);
    }
}
