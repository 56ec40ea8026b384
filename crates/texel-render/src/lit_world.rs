//! A lit, textured world: the book's demos are lists of render items (mesh,
//! world matrix, material with a texture) drawn with one shader. Scenes
//! describe their items; this draws them, with the chapter 9 Default.hlsl
//! or a scene's own lit shader (the normal-map scene's NormalMap.hlsl, whose
//! materials also carry a normal map).

use crate::context::GpuContext;
use crate::gpu;
use crate::lit::{GpuMesh, LitPipeline, LitShader, UniformBuffer, clear_color};
use crate::sampling::{SampledBinding, SampledTexture, SamplerCache, plan_for};
use crate::target::RenderTarget;
use crate::uniforms::{MaterialUniform, ObjectUniform, PassUniform};
use glam::Mat4;
use texel_core::camera::OrbitCamera;
use texel_core::d3d12_sampler::SamplerDesc;
use texel_core::lighting::{DirectionalLight, Material, three_point_rig};
use texel_core::state::{LitView, TextureTransforms};

/// A material: lighting constants, a diffuse texture and, for a shader with
/// normal maps, its normal map. Its name keys its `gMatTransform` in
/// [`TextureTransforms::materials`].
pub struct WorldMaterial {
    pub name: &'static str,
    pub material: Material,
    pub texture: SampledTexture,
    pub normal_map: Option<SampledTexture>,
}

impl WorldMaterial {
    pub fn new(name: &'static str, material: Material, texture: SampledTexture) -> Self {
        Self { name, material, texture, normal_map: None }
    }
}

/// A render item. Its name keys its `gTexTransform` in
/// [`TextureTransforms::objects`]; items may share a name (the ten columns).
#[derive(Clone, Debug)]
pub struct WorldObject {
    pub name: &'static str,
    pub mesh: usize,
    pub material: usize,
    pub world_from_object: Mat4,
}

struct GpuObject {
    object: UniformBuffer<ObjectUniform>,
    material: UniformBuffer<MaterialUniform>,
    bind_group: wgpu::BindGroup,
}

struct MaterialSlot {
    name: &'static str,
    material: Material,
    diffuse: SampledBinding,
    normal_map: Option<wgpu::BindGroup>,
}

/// What a frame needs besides the world itself.
pub struct WorldFrame<'a> {
    pub camera: &'a OrbitCamera,
    pub lights: [DirectionalLight; 3],
    pub transforms: &'a TextureTransforms,
    pub sampler: SamplerDesc,
    pub time: f32,
}

impl<'a> WorldFrame<'a> {
    /// The view's camera, sampler and transforms, with the book's three lights at its strengths.
    pub fn new(view: &'a LitView, time: f32) -> Self {
        Self {
            camera: &view.camera,
            lights: three_point_rig(view.light_strengths),
            transforms: &view.texture_transforms,
            sampler: view.sampler,
            time,
        }
    }
}

pub struct LitWorld {
    scene: &'static str,
    pipeline: LitPipeline,
    pass: UniformBuffer<PassUniform>,
    pass_bind_group: wgpu::BindGroup,
    meshes: Vec<GpuMesh>,
    materials: Vec<MaterialSlot>,
    objects: Vec<(WorldObject, GpuObject)>,
    samplers: SamplerCache,
}

impl LitWorld {
    /// A world drawn with the chapter 9 shader. Objects are drawn in the
    /// order given (the Waves demo draws the water last).
    pub fn new(
        gpu: &GpuContext,
        scene: &'static str,
        meshes: Vec<GpuMesh>,
        materials: Vec<WorldMaterial>,
        objects: Vec<WorldObject>,
    ) -> Self {
        Self::with_shader(gpu, scene, &LitShader::chapter_9(), meshes, materials, objects)
    }

    /// A world drawn with `shader`.
    pub fn with_shader(
        gpu: &GpuContext,
        scene: &'static str,
        shader: &LitShader,
        meshes: Vec<GpuMesh>,
        materials: Vec<WorldMaterial>,
        objects: Vec<WorldObject>,
    ) -> Self {
        let pipeline = LitPipeline::new(gpu, scene, shader);
        let label = |what: &str| gpu::label(scene, what);
        let identity = PassUniform::new(Mat4::IDENTITY, glam::Vec3::ZERO, 0.0, &three_point_rig([0.0; 3]));
        let pass = UniformBuffer::new(gpu, &label("pass"), identity);
        let mut pass_buffers = vec![&pass.buffer];
        pass_buffers.extend(shader.pass_extra.as_ref());
        let pass_bind_group =
            gpu::buffers_bind_group(gpu, &label("pass_bind_group"), &pipeline.pass_layout, &pass_buffers);
        let objects = objects
            .into_iter()
            .map(|item| {
                let material = materials.get(item.material).map(|m| m.material).unwrap_or_default();
                let object = UniformBuffer::new(
                    gpu,
                    &label(&format!("{}::object", item.name)),
                    ObjectUniform {
                        world_from_object: item.world_from_object.to_cols_array_2d(),
                        tex_transform: Mat4::IDENTITY.to_cols_array_2d(),
                    },
                );
                let material = UniformBuffer::new(
                    gpu,
                    &label(&format!("{}::material", item.name)),
                    MaterialUniform::new(&material, Mat4::IDENTITY),
                );
                let bind_group = gpu::buffers_bind_group(
                    gpu,
                    &label(&format!("{}::object_bind_group", item.name)),
                    &pipeline.object_layout,
                    &[&object.buffer, &material.buffer],
                );
                (item, GpuObject { object, material, bind_group })
            })
            .collect();
        let mut world = Self {
            scene,
            pipeline,
            pass,
            pass_bind_group,
            meshes,
            materials: Vec::with_capacity(materials.len()),
            objects,
            samplers: SamplerCache::default(),
        };
        for m in materials {
            let diffuse = SampledBinding::new(gpu, &label(m.name), m.texture);
            let normal_map =
                m.normal_map.as_ref().and_then(|texture| world.normal_map_bind_group(gpu, m.name, texture));
            world.materials.push(MaterialSlot { name: m.name, material: m.material, diffuse, normal_map });
        }
        world
    }

    fn normal_map_bind_group(&self, gpu: &GpuContext, name: &str, texture: &SampledTexture) -> Option<wgpu::BindGroup> {
        let layout = self.pipeline.normal_map_layout.as_ref()?;
        Some(gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(&gpu::label(self.scene, &format!("{name}::normal_map_bind_group"))),
            layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(&texture.view),
            }],
        }))
    }

    pub fn mesh(&self, index: usize) -> &GpuMesh {
        &self.meshes[index]
    }

    /// The render items, in drawing order.
    pub fn objects(&self) -> impl Iterator<Item = &WorldObject> {
        self.objects.iter().map(|(item, _)| item)
    }

    pub fn material_name(&self, index: usize) -> Option<&'static str> {
        self.materials.get(index).map(|m| m.name)
    }

    /// Material `index`'s diffuse texture as the code path describes it (its SRV heap slot is `index`).
    pub fn texture_facts(&self, index: usize) -> Option<texel_core::lecture::code_path::TextureFacts> {
        let slot = self.materials.get(index)?;
        Some(slot.diffuse.texture().facts(index as u32, self.materials.len() as u32))
    }

    pub fn material_mut(&mut self, index: usize) -> Option<&mut Material> {
        self.materials.get_mut(index).map(|m| &mut m.material)
    }

    /// Replaces a material's diffuse texture (a loaded file, for example).
    pub fn set_texture(&mut self, index: usize, texture: SampledTexture) {
        if let Some(m) = self.materials.get_mut(index) {
            m.diffuse.set_texture(texture);
        }
    }

    /// Replaces a material's normal map (a shader with normal maps only):
    /// upload it as UNORM with renormalised mips.
    pub fn set_normal_map(&mut self, gpu: &GpuContext, index: usize, texture: &SampledTexture) {
        let Some(name) = self.material_name(index) else { return };
        let bind_group = self.normal_map_bind_group(gpu, name, texture);
        if let Some(m) = self.materials.get_mut(index) {
            m.normal_map = bind_group;
        }
    }

    /// The pass bind group (group 0), for a scene's extra pipelines that
    /// draw into the same pass (the normal-map scene's TBN lines).
    pub fn pass_bind_group(&self) -> &wgpu::BindGroup {
        &self.pass_bind_group
    }

    pub fn pass_layout(&self) -> &wgpu::BindGroupLayout {
        &self.pipeline.pass_layout
    }

    /// The compiled shader module, for a scene's extra entry points.
    pub fn module(&self) -> &wgpu::ShaderModule {
        &self.pipeline.module
    }

    /// A PNG, JPEG or DDS file the user opened, as material `index`'s diffuse map.
    pub fn open_colour_file(
        &mut self,
        gpu: &GpuContext,
        index: usize,
        name: &str,
        bytes: Vec<u8>,
    ) -> Result<String, crate::RenderError> {
        let (texture, what) = crate::texture_file::open_colour(gpu, self.scene, name, bytes)?;
        let material = self.material_name(index).unwrap_or("?");
        self.set_texture(index, texture);
        Ok(format!("{what} is now the {material} material's diffuse map"))
    }

    /// Draws every item; returns the pass so a scene can draw more into it.
    pub fn render<'e>(
        &mut self,
        gpu: &GpuContext,
        encoder: &'e mut wgpu::CommandEncoder,
        target: &RenderTarget,
        frame: &WorldFrame<'_>,
    ) -> wgpu::RenderPass<'e> {
        let camera = frame.camera;
        self.pass.set(
            gpu,
            PassUniform::new(camera.clip_from_world(target.aspect()), camera.eye(), frame.time, &frame.lights),
        );
        for (item, gpu_object) in &mut self.objects {
            let tex = frame.transforms.object(item.name).matrix_at(frame.time);
            let Some(slot) = self.materials.get(item.material) else { continue };
            let mat = frame.transforms.material(slot.name).matrix_at(frame.time);
            gpu_object.object.set(
                gpu,
                ObjectUniform {
                    world_from_object: item.world_from_object.to_cols_array_2d(),
                    tex_transform: tex.to_cols_array_2d(),
                },
            );
            gpu_object.material.set(gpu, MaterialUniform::new(&slot.material, mat));
        }
        let plan = plan_for(&gpu.caps, &frame.sampler);
        for slot in &mut self.materials {
            slot.diffuse.prepare(gpu, &mut self.samplers, &self.pipeline.texture_layout, &plan);
        }
        let mut pass = target.begin_clear_pass(encoder, &gpu::label(self.scene, "pass"), clear_color());
        pass.set_pipeline(&self.pipeline.pipeline);
        pass.set_bind_group(0, &self.pass_bind_group, &[]);
        let normal_maps = self.pipeline.normal_map_layout.is_some();
        for (item, gpu_object) in &self.objects {
            let Some(slot) = self.materials.get(item.material) else { continue };
            let Some(textures) = slot.diffuse.bind_group(&plan.native) else { continue };
            pass.set_bind_group(1, &gpu_object.bind_group, &[]);
            pass.set_bind_group(2, textures, &[]);
            if normal_maps {
                // A material without its normal map cannot be drawn by this shader.
                let Some(normal_map) = &slot.normal_map else { continue };
                pass.set_bind_group(3, normal_map, &[]);
            }
            if let Some(mesh) = self.meshes.get(item.mesh) {
                mesh.draw(&mut pass);
            }
        }
        pass
    }
}

/// A procedural colour texture with its linear-space mip chain, ready to bind.
pub fn colour_texture(
    gpu: &GpuContext,
    label: &str,
    image: texel_core::RgbaImage,
) -> Result<SampledTexture, crate::RenderError> {
    use texel_core::mip::{ColorSpace, MipChain};
    let chain = MipChain::generate(image, ColorSpace::Srgb)?;
    crate::texture::upload_mip_chain(gpu, label, &chain, ColorSpace::Srgb)
}
