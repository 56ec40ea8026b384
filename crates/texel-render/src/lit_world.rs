//! A lit, textured world: the book's chapter 9 demos are lists of render
//! items (mesh, world matrix, material with a texture) drawn with
//! Default.hlsl. Scenes describe their items; this draws them.

use crate::context::GpuContext;
use crate::lit::{GpuMesh, LitPipeline, UniformBuffer, clear_color};
use crate::sampling::{SampledBinding, SampledTexture, SamplerCache, plan_for};
use crate::target::RenderTarget;
use crate::uniforms::{MaterialUniform, ObjectUniform, PassUniform};
use glam::Mat4;
use texel_core::camera::OrbitCamera;
use texel_core::d3d12_sampler::SamplerDesc;
use texel_core::lighting::{Material, three_point_rig};
use texel_core::state::TextureTransforms;

/// A material: lighting constants and a diffuse texture. Its name keys its
/// `gMatTransform` in [`TextureTransforms::materials`].
pub struct WorldMaterial {
    pub name: &'static str,
    pub material: Material,
    pub texture: SampledTexture,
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

/// What a frame needs besides the world itself.
pub struct WorldFrame<'a> {
    pub camera: &'a OrbitCamera,
    pub light_strengths: [f32; 3],
    pub transforms: &'a TextureTransforms,
    pub sampler: SamplerDesc,
    pub time: f32,
}

impl<'a> WorldFrame<'a> {
    pub fn new(view: &'a texel_core::state::LitView, time: f32) -> Self {
        Self {
            camera: &view.camera,
            light_strengths: view.light_strengths,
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
    materials: Vec<(&'static str, Material)>,
    textures: Vec<SampledBinding>,
    objects: Vec<(WorldObject, GpuObject)>,
    samplers: SamplerCache,
}

impl LitWorld {
    /// Objects are drawn in the order given (the Waves demo draws the water last).
    pub fn new(
        gpu: &GpuContext,
        scene: &'static str,
        meshes: Vec<GpuMesh>,
        materials: Vec<WorldMaterial>,
        objects: Vec<WorldObject>,
    ) -> Self {
        let pipeline = LitPipeline::new(gpu, scene, crate::shaders::DEFAULT);
        let label = |what: &str| format!("texel_render::{scene}::{what}");
        let identity = PassUniform::new(Mat4::IDENTITY, glam::Vec3::ZERO, 0.0, &three_point_rig([0.0; 3]));
        let pass = UniformBuffer::new(gpu, &label("pass"), identity);
        let pass_bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(&label("pass_bind_group")),
            layout: &pipeline.pass_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: pass.buffer.as_entire_binding() }],
        });
        let objects = objects
            .into_iter()
            .map(|item| {
                let material = &materials[item.material].material;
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
                    MaterialUniform::new(material, Mat4::IDENTITY),
                );
                let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some(&label(&format!("{}::object_bind_group", item.name))),
                    layout: &pipeline.object_layout,
                    entries: &[
                        wgpu::BindGroupEntry { binding: 0, resource: object.buffer.as_entire_binding() },
                        wgpu::BindGroupEntry { binding: 1, resource: material.buffer.as_entire_binding() },
                    ],
                });
                (item, GpuObject { object, material, bind_group })
            })
            .collect();
        let textures = materials.iter().map(|m| SampledBinding::new(gpu, &label(m.name), m.texture.clone())).collect();
        Self {
            scene,
            pipeline,
            pass,
            pass_bind_group,
            meshes,
            materials: materials.into_iter().map(|m| (m.name, m.material)).collect(),
            textures,
            objects,
            samplers: SamplerCache::default(),
        }
    }

    pub fn mesh(&self, index: usize) -> &GpuMesh {
        &self.meshes[index]
    }

    pub fn material_mut(&mut self, index: usize) -> &mut Material {
        &mut self.materials[index].1
    }

    /// Replaces a material's diffuse texture (a loaded file, for example).
    pub fn set_texture(&mut self, index: usize, texture: SampledTexture) {
        if let Some(binding) = self.textures.get_mut(index) {
            binding.set_texture(texture);
        }
    }

    /// A PNG, JPEG or DDS file the user opened, as material `index`'s diffuse map.
    pub fn open_colour_file(
        &mut self,
        gpu: &GpuContext,
        index: usize,
        name: &str,
        bytes: Vec<u8>,
    ) -> Result<String, crate::RenderError> {
        let file = crate::texture_file::decode(name, bytes)?;
        let description = file.description.clone();
        let material = self.materials.get(index).map_or("?", |(material, _)| material);
        let (texture, upload) = file.upload_colour(gpu, &format!("texel_render::{}::opened::{name}", self.scene))?;
        self.set_texture(index, texture);
        Ok(format!("{name} ({description}; {upload}) is now the {material} material's diffuse map"))
    }

    pub fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        frame: &WorldFrame<'_>,
    ) {
        let camera = frame.camera;
        self.pass.set(
            gpu,
            PassUniform::new(
                camera.clip_from_world(target.aspect()),
                camera.eye(),
                frame.time,
                &three_point_rig(frame.light_strengths),
            ),
        );
        for (item, gpu_object) in &mut self.objects {
            let tex = frame.transforms.object(item.name).matrix_at(frame.time);
            let (material_name, material) = &self.materials[item.material];
            let mat = frame.transforms.material(material_name).matrix_at(frame.time);
            gpu_object.object.set(
                gpu,
                ObjectUniform {
                    world_from_object: item.world_from_object.to_cols_array_2d(),
                    tex_transform: tex.to_cols_array_2d(),
                },
            );
            gpu_object.material.set(gpu, MaterialUniform::new(material, mat));
        }
        let plan = plan_for(&gpu.caps, &frame.sampler);
        for texture in &mut self.textures {
            texture.prepare(gpu, &mut self.samplers, &self.pipeline.texture_layout, &plan);
        }
        let mut pass = target.begin_clear_pass(encoder, &format!("texel_render::{}::pass", self.scene), clear_color());
        pass.set_pipeline(&self.pipeline.pipeline);
        pass.set_bind_group(0, &self.pass_bind_group, &[]);
        for (item, gpu_object) in &self.objects {
            pass.set_bind_group(1, &gpu_object.bind_group, &[]);
            let Some(textures) = self.textures[item.material].bind_group(&plan.native) else {
                continue;
            };
            pass.set_bind_group(2, textures, &[]);
            self.meshes[item.mesh].draw(&mut pass);
        }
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
    let texture = crate::texture::upload_mip_chain(gpu, label, &chain, ColorSpace::Srgb);
    Ok(SampledTexture::new(&texture, label))
}
