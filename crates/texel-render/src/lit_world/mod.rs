//! A lit, textured world: the book's demos are lists of render items (mesh,
//! world matrix, material with a texture) drawn with one shader. Scenes
//! describe their items; this draws them, with the chapter 9 Default.hlsl
//! or a scene's own lit shader (the normal-map scene's, after the NormalMap demo's Default.hlsl, whose
//! materials also carry a normal map and see the sky's cube map).
//!
//! Each frame follows the state's [`LitView`]: its materials, ambient light,
//! colour space (as the book: UNORM textures and output; or sRGB-correct)
//! and each texture's mip levels. The split view draws the left half as the
//! book and the right half sRGB-correct, with the same camera.

mod inspect;
pub mod student;

pub use crate::inspect_pass::{InspectFrame, PendingPixel};

use crate::context::GpuContext;
use crate::gpu;
use crate::lit::{GpuMesh, LitPipeline, LitShader, UniformBuffer, clear_color};
use crate::material_texture::{MaterialTexture, TextureSource, Variant};
use crate::sampling::{SampledTexture, SamplerCache, plan_for};
use crate::target::RenderTarget;
use crate::uniforms::{MaterialUniform, ObjectUniform, PassUniform};
use glam::Mat4;
use std::sync::Arc;
use texel_core::camera::Viewpoint;
use texel_core::lighting::{DirectionalLight, three_point_rig};
use texel_core::state::{ColourSpace, LitView};

/// A material: its name (which keys its constants in [`LitView::materials`],
/// its mip levels and its `gMatTransform`), a diffuse texture and, for a
/// shader with normal maps, its normal map.
pub struct WorldMaterial {
    pub name: &'static str,
    pub texture: TextureSource,
    pub normal_map: Option<SampledTexture>,
}

impl WorldMaterial {
    /// A material whose diffuse texture is made in code.
    pub fn generated(name: &'static str, image: texel_core::RgbaImage) -> Self {
        Self { name, texture: TextureSource::Image(Arc::new(image)), normal_map: None }
    }
}

/// A render item. Its name keys its `gTexTransform` in
/// [`texel_core::state::TextureTransforms::objects`]; items may share a name (the ten columns).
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
    visible: bool,
}

struct MaterialSlot {
    name: &'static str,
    diffuse: MaterialTexture,
    /// Group 3 by colour space (book, sRGB-correct): the normal map and,
    /// with an environment, that colour space's cube map.
    normal_map: [Option<wgpu::BindGroup>; 2],
}

/// What a frame needs besides the world itself.
pub struct WorldFrame<'a> {
    pub view: &'a LitView,
    pub viewpoint: &'a dyn Viewpoint,
    pub lights: [DirectionalLight; 3],
    pub time: f32,
}

impl<'a> WorldFrame<'a> {
    /// The view's orbit camera, with the book's three lights at its strengths.
    pub fn new(view: &'a LitView, time: f32) -> Self {
        Self { view, viewpoint: &view.camera, lights: three_point_rig(view.light_strengths), time }
    }

    /// The colour spaces drawn and where: the whole target in the view's, or
    /// the left half as the book and the right half sRGB-correct.
    pub fn halves(&self, target: &RenderTarget) -> Vec<(ColourSpace, [u32; 4])> {
        let (width, height) = target.size();
        if split(self.view, width) {
            let left = width / 2;
            vec![(ColourSpace::Book, [0, 0, left, height]), (ColourSpace::SrgbCorrect, [left, 0, width - left, height])]
        } else {
            vec![(self.view.colour_space, [0, 0, width, height])]
        }
    }
}

/// Whether a picture `width` pixels wide is drawn split (it needs a column a side).
fn split(view: &LitView, width: u32) -> bool {
    view.split_view && width >= 2
}

/// The colour space drawn at column `x` of a picture `width` pixels wide:
/// the halves [`WorldFrame::halves`] draws.
pub fn colour_space_at(view: &LitView, x: u32, width: u32) -> ColourSpace {
    match (split(view, width), x < width / 2) {
        (true, true) => ColourSpace::Book,
        (true, false) => ColourSpace::SrgbCorrect,
        (false, _) => view.colour_space,
    }
}

fn space_index(colour_space: ColourSpace) -> usize {
    usize::from(colour_space.is_srgb())
}

pub struct LitWorld {
    scene: &'static str,
    pipeline: LitPipeline,
    /// The scene's extra pass uniform (group 0 binding 1), for the inspection pass's bind groups.
    pass_extra: Option<wgpu::Buffer>,
    /// The inspection pass, made when first asked for.
    inspector: Option<inspect::Inspector>,
    /// The inspector recomputes the lighting (chapter 9's shader).
    book_lighting: bool,
    /// By colour space: book, sRGB-correct.
    passes: [(UniformBuffer<PassUniform>, wgpu::BindGroup); 2],
    meshes: Vec<GpuMesh>,
    materials: Vec<MaterialSlot>,
    objects: Vec<(WorldObject, GpuObject)>,
    samplers: SamplerCache,
    /// Group 3 of a shader with layers (the multitexturing exercises).
    layers: Option<wgpu::BindGroup>,
}

impl LitWorld {
    /// A world drawn with the chapter 9 shader. Objects are drawn in the
    /// order given (the Waves demo draws the water first).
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
        let layers = shader.layers.as_ref().zip(pipeline.layers_layout.as_ref()).map(|(layers, layout)| {
            gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(&label("layers_bind_group")),
                layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&layers.views[0]) },
                    wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::TextureView(&layers.views[1]) },
                    wgpu::BindGroupEntry { binding: 2, resource: wgpu::BindingResource::Sampler(&layers.sampler) },
                ],
            })
        });
        let passes = ColourSpace::ALL.map(|space| {
            let initial =
                PassUniform::new(Mat4::IDENTITY, glam::Vec3::ZERO, 0.0, [0.0; 4], &three_point_rig([0.0; 3]), space);
            let what = if space.is_srgb() { "pass::srgb" } else { "pass::book" };
            let pass = UniformBuffer::new(gpu, &label(what), initial);
            let mut buffers = vec![&pass.buffer];
            buffers.extend(shader.pass_extra.as_ref());
            let bind_group =
                gpu::buffers_bind_group(gpu, &label(&format!("{what}_bind_group")), &pipeline.pass_layout, &buffers);
            (pass, bind_group)
        });
        let objects = objects
            .into_iter()
            .map(|item| {
                let object = UniformBuffer::new(
                    gpu,
                    &label(&format!("{}::object", item.name)),
                    ObjectUniform {
                        world_from_object: item.world_from_object.to_cols_array_2d(),
                        tex_transform: Mat4::IDENTITY.to_cols_array_2d(),
                        ids: [0; 4],
                    },
                );
                let material = UniformBuffer::new(
                    gpu,
                    &label(&format!("{}::material", item.name)),
                    MaterialUniform::new(&Default::default(), Mat4::IDENTITY),
                );
                let bind_group = gpu::buffers_bind_group(
                    gpu,
                    &label(&format!("{}::object_bind_group", item.name)),
                    &pipeline.object_layout,
                    &[&object.buffer, &material.buffer],
                );
                (item, GpuObject { object, material, bind_group, visible: true })
            })
            .collect();
        let mut world = Self {
            scene,
            pipeline,
            pass_extra: shader.pass_extra.clone(),
            inspector: None,
            book_lighting: shader.book_lighting,
            passes,
            meshes,
            materials: Vec::with_capacity(materials.len()),
            objects,
            samplers: SamplerCache::default(),
            layers,
        };
        for m in materials {
            let diffuse = MaterialTexture::new(&label(m.name), m.texture);
            let normal_map = match &m.normal_map {
                Some(texture) => world.normal_map_bind_groups(gpu, m.name, texture, shader),
                None => [None, None],
            };
            world.materials.push(MaterialSlot { name: m.name, diffuse, normal_map });
        }
        world
    }

    fn normal_map_bind_groups(
        &self,
        gpu: &GpuContext,
        name: &str,
        texture: &SampledTexture,
        shader: &LitShader,
    ) -> [Option<wgpu::BindGroup>; 2] {
        let Some(layout) = self.pipeline.normal_map_layout.as_ref() else { return [None, None] };
        ColourSpace::ALL.map(|space| {
            let mut entries =
                vec![wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&texture.view) }];
            if let Some(environment) = &shader.environment {
                entries.push(wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&environment.cubes[space_index(space)]),
                });
                entries.push(wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(&environment.sampler),
                });
            }
            Some(gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(&gpu::label(self.scene, &format!("{name}::normal_map_bind_group"))),
                layout,
                entries: &entries,
            }))
        })
    }

    pub fn mesh(&self, index: usize) -> &GpuMesh {
        &self.meshes[index]
    }

    /// The render items, in drawing order.
    pub fn objects(&self) -> impl Iterator<Item = &WorldObject> {
        self.objects.iter().map(|(item, _)| item)
    }

    /// Draws only the items `keep` accepts (a scene's layouts).
    pub fn show_only(&mut self, keep: impl Fn(&WorldObject) -> bool) {
        for (item, gpu_object) in &mut self.objects {
            gpu_object.visible = keep(item);
        }
    }

    /// Moves an item (the Waves demo's box, placed by the state).
    pub fn set_world_from_object(&mut self, index: usize, world_from_object: Mat4) {
        if let Some((item, _)) = self.objects.get_mut(index) {
            item.world_from_object = world_from_object;
        }
    }

    /// The materials' names in SRV heap order, up to the last one an item
    /// draws with (a scene's spare material, the Shapes' untextured white,
    /// is in the heap only while an item uses it).
    pub fn material_names(&self) -> Vec<String> {
        self.materials.iter().take(self.heap_size()).map(|m| m.name.to_owned()).collect()
    }

    /// How many materials the SRV heap holds: up to the last one used.
    fn heap_size(&self) -> usize {
        self.objects.iter().map(|(item, _)| item.material + 1).max().unwrap_or(0).min(self.materials.len())
    }

    /// The index of material `name`.
    pub fn material_index(&self, name: &str) -> Option<usize> {
        self.materials.iter().position(|m| m.name == name)
    }

    /// Draws item `index` with material `material` (a scene's per-item choice).
    pub fn set_material(&mut self, index: usize, material: usize) {
        if material < self.materials.len()
            && let Some((item, _)) = self.objects.get_mut(index)
        {
            item.material = material;
        }
    }

    pub fn material_name(&self, index: usize) -> Option<&'static str> {
        self.materials.get(index).map(|m| m.name)
    }

    /// Material `index`'s diffuse texture as the code path describes it
    /// (its SRV heap slot is `index`), in `view`'s colour space and mip levels.
    pub fn texture_facts(&self, index: usize, view: &LitView) -> Option<texel_core::lecture::code_path::TextureFacts> {
        let slot = self.materials.get(index)?;
        let variant = Variant::new(view.colour_space, view.mip_levels(slot.name));
        Some(slot.diffuse.facts(variant, index as u32, self.heap_size().max(index + 1) as u32))
    }

    /// Replaces a material's diffuse texture (a loaded file, for example).
    pub fn set_texture(&mut self, index: usize, texture: TextureSource) {
        if let Some(m) = self.materials.get_mut(index) {
            m.diffuse.set_source(texture);
        }
    }

    /// Replaces a material's normal map (a shader with normal maps only):
    /// upload it as UNORM with renormalised mips.
    pub fn set_normal_map(&mut self, gpu: &GpuContext, index: usize, texture: &SampledTexture, shader: &LitShader) {
        let Some(name) = self.material_name(index) else { return };
        let bind_groups = self.normal_map_bind_groups(gpu, name, texture, shader);
        if let Some(m) = self.materials.get_mut(index) {
            m.normal_map = bind_groups;
        }
    }

    /// The pass bind group (group 0) of a colour space, for a scene's extra
    /// pipelines that draw into the same pass (the normal-map scene's TBN
    /// lines and sky).
    pub fn pass_bind_group(&self, colour_space: ColourSpace) -> &wgpu::BindGroup {
        &self.passes[space_index(colour_space)].1
    }

    pub fn pass_layout(&self) -> &wgpu::BindGroupLayout {
        &self.pipeline.pass_layout
    }

    /// Draws with `source` from now on: a student's shader, already checked
    /// by [`crate::student_shader::check`] against this world's bindings.
    pub fn replace_shader(&mut self, gpu: &GpuContext, source: &str) {
        self.pipeline.replace_shader(gpu, self.scene, source);
    }

    /// The compiled shader module, for a scene's extra entry points.
    pub fn module(&self) -> &wgpu::ShaderModule {
        &self.pipeline.module
    }

    /// A PNG, JPEG or DDS file the user opened, as material `index`'s diffuse map.
    pub fn open_colour_file(
        &mut self,
        index: usize,
        name: &str,
        bytes: Vec<u8>,
        gpu: &GpuContext,
    ) -> Result<crate::opened::Opened, crate::RenderError> {
        let (texture, what) = crate::texture_file::open_colour_source(gpu, self.scene, name, bytes)?;
        let material = self.material_name(index).unwrap_or("?").to_owned();
        self.set_texture(index, texture);
        Ok(what.now(crate::opened::Now::Material(material)))
    }

    /// Draws every visible item, in each half of the frame's colour spaces;
    /// returns the pass (scissor back to the whole target) so a scene can
    /// draw more into it.
    pub fn render<'e>(
        &mut self,
        gpu: &GpuContext,
        encoder: &'e mut wgpu::CommandEncoder,
        target: &RenderTarget,
        frame: &WorldFrame<'_>,
    ) -> wgpu::RenderPass<'e> {
        let view = frame.view;
        let halves = frame.halves(target);
        let clip_from_world = frame.viewpoint.clip_from_world(target.aspect());
        for (space, _) in &halves {
            self.passes[space_index(*space)].0.set(
                gpu,
                PassUniform::new(
                    clip_from_world,
                    frame.viewpoint.eye(),
                    frame.time,
                    view.ambient_light,
                    &frame.lights,
                    *space,
                ),
            );
        }
        for (index, (item, gpu_object)) in self.objects.iter_mut().enumerate() {
            let tex = view.texture_transforms.object(item.name).matrix_at(frame.time);
            let Some(slot) = self.materials.get(item.material) else { continue };
            let mat = view.texture_transforms.material(slot.name).matrix_at(frame.time);
            gpu_object.object.set(
                gpu,
                ObjectUniform {
                    world_from_object: item.world_from_object.to_cols_array_2d(),
                    tex_transform: tex.to_cols_array_2d(),
                    ids: [index as u32, item.material as u32, 0, 0],
                },
            );
            gpu_object.material.set(gpu, MaterialUniform::new(&view.material(slot.name), mat));
        }
        let plan = plan_for(&gpu.caps, &view.sampler);
        for (space, _) in &halves {
            for slot in &mut self.materials {
                let variant = Variant::new(*space, view.mip_levels(slot.name));
                if let Err(err) =
                    slot.diffuse.prepare(gpu, variant, &mut self.samplers, &self.pipeline.texture_layout, &plan)
                {
                    log::error!("the {} texture could not be uploaded: {err}", slot.name);
                }
            }
        }
        let mut pass = target.begin_clear_pass(encoder, &gpu::label(self.scene, "pass"), clear_color());
        pass.set_pipeline(&self.pipeline.pipeline);
        for (space, [x, y, width, height]) in &halves {
            pass.set_scissor_rect(*x, *y, *width, *height);
            pass.set_bind_group(0, &self.passes[space_index(*space)].1, &[]);
            self.draw_items(&mut pass, view, *space, &plan);
        }
        let (width, height) = target.size();
        pass.set_scissor_rect(0, 0, width, height);
        pass
    }

    /// Draws the visible items with groups 1 to 3 (the caller sets the
    /// pipeline and group 0), their textures in `space`'s variant.
    fn draw_items(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        view: &LitView,
        space: ColourSpace,
        plan: &texel_core::sampler_plan::SamplerPlan,
    ) {
        let normal_maps = self.pipeline.normal_map_layout.is_some();
        if let Some(layers) = &self.layers {
            pass.set_bind_group(3, layers, &[]);
        }
        for (item, gpu_object) in &self.objects {
            if !gpu_object.visible {
                continue;
            }
            let Some(slot) = self.materials.get(item.material) else { continue };
            let variant = Variant::new(space, view.mip_levels(slot.name));
            let Some(textures) = slot.diffuse.binding(variant).and_then(|b| b.bind_group(&plan.native)) else {
                continue;
            };
            pass.set_bind_group(1, &gpu_object.bind_group, &[]);
            pass.set_bind_group(2, textures, &[]);
            if normal_maps {
                // A material without its normal map cannot be drawn by this shader.
                let Some(normal_map) = &slot.normal_map[space_index(space)] else { continue };
                pass.set_bind_group(3, normal_map, &[]);
            }
            if let Some(mesh) = self.meshes.get(item.mesh) {
                mesh.draw(pass);
            }
        }
    }
}
