//! The grid's uv rule on the grid (Shapes' floor, the Hills): the grid's
//! edges as lines coloured by (u, v), drawn into a lit world's pass, and
//! the readout for the vertex under the cursor: i, j, its (u, v) and its
//! texC after gTexTransform and gMatTransform.

use crate::context::GpuContext;
use crate::gpu;
use crate::lit_world::LitWorld;
use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use texel_core::geometry::{grid_uv, grid_vertex_at};
use texel_core::mesh::MeshData;
use texel_core::state::LitView;
use wgpu::util::DeviceExt;

/// The overlay's shader: the lit scenes' Pass, then `shaders/grid_overlay.wgsl`.
pub fn shader_source() -> String {
    format!("{}\n{}", crate::shaders::LIGHTING, crate::wgsl!("shaders/grid_overlay.wgsl"))
}

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
struct GridVertex {
    position: [f32; 3],
    uv: [f32; 2],
}
const _: () = assert!(size_of::<GridVertex>() == 20);

/// Lines lie this far above the surface, so the depth test keeps them visible.
const LIFT: f32 = 0.03;

/// One grid of `m` x `n` vertices in a lit world: its lines and its CPU mesh.
pub struct GridOverlay {
    pipeline: wgpu::RenderPipeline,
    lines: wgpu::Buffer,
    count: u32,
    mesh: MeshData,
    m: u32,
    n: u32,
    world_from_object: Mat4,
    /// The render item's name (its gTexTransform) and its material's (gMatTransform).
    object: &'static str,
    material: &'static str,
}

/// The grid an overlay draws the lines of.
pub struct GridMesh {
    /// The m x n grid as `create_grid` / `create_hills` made it.
    pub mesh: MeshData,
    /// (m, n): rows and columns of vertices.
    pub size: (u32, u32),
    pub world_from_object: Mat4,
    /// The render item's name (its gTexTransform) and its material's (gMatTransform).
    pub names: (&'static str, &'static str),
}

impl GridOverlay {
    /// The lines of `grid`, drawn with `world`'s pass.
    pub fn new(gpu: &GpuContext, scene: &str, world: &LitWorld, grid: GridMesh) -> Self {
        let GridMesh { mesh, size: (m, n), world_from_object, names: (object, material) } = grid;
        let vertex = |i: u32, j: u32| {
            let v = mesh.vertices.get((i * n + j) as usize).map_or([0.0; 3], |v| v.position);
            let p = world_from_object.transform_point3(Vec3::from(v)) + Vec3::Y * LIFT;
            GridVertex { position: p.to_array(), uv: grid_uv(i, j, m, n) }
        };
        let mut lines = Vec::new();
        for i in 0..m {
            for j in 0..n {
                if j + 1 < n {
                    lines.extend([vertex(i, j), vertex(i, j + 1)]);
                }
                if i + 1 < m {
                    lines.extend([vertex(i, j), vertex(i + 1, j)]);
                }
            }
        }
        let buffer = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&gpu::label(scene, "grid_uv_lines")),
            contents: bytemuck::cast_slice(&lines),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let module = gpu::shader_module(gpu, &gpu::label(scene, "grid_uv_shader"), &shader_source());
        let layout = gpu::pipeline_layout(gpu, &gpu::label(scene, "grid_uv_layout"), &[world.pass_layout()]);
        let pipeline = gpu::scene_pipeline(
            &gpu.device,
            gpu::ScenePipeline {
                label: &gpu::label(scene, "grid_uv_pipeline"),
                layout: &layout,
                module: &module,
                vertex_entry: "vs_grid",
                fragment_entry: "fs_grid",
                vertex_buffer: wgpu::VertexBufferLayout {
                    array_stride: size_of::<GridVertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x2],
                },
                primitive: wgpu::PrimitiveState { topology: wgpu::PrimitiveTopology::LineList, ..Default::default() },
                depth_compare: wgpu::CompareFunction::LessEqual,
                depth_write: false,
                color_format: gpu::COLOR_FORMAT,
            },
        );
        Self { pipeline, lines: buffer, count: lines.len() as u32, mesh, m, n, world_from_object, object, material }
    }

    /// Draws the lines into the world's pass.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, world: &LitWorld) {
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, world.pass_bind_group(texel_core::state::ColourSpace::Book), &[]);
        pass.set_vertex_buffer(0, self.lines.slice(..));
        pass.draw(0..self.count, 0..1);
    }

    /// The grid vertex under the cursor at `at` (0..1 of the picture): i, j,
    /// (u, v) by the rule, and texC after the view's transforms at `time`.
    pub fn inspect(&self, view: &LitView, at: [f32; 2], aspect: f32, time: f32) -> Vec<(String, String)> {
        let Some((origin, direction)) = texel_core::pick::ray_through(view.camera.clip_from_world(aspect), at.into())
        else {
            return Vec::new();
        };
        let Some(hit) = texel_core::pick::pick(&[(&self.mesh, self.world_from_object)], origin, direction) else {
            return Vec::new();
        };
        let (i, j) = grid_vertex_at(hit.uv.to_array(), self.m, self.n);
        let uv = grid_uv(i, j, self.m, self.n);
        let tex = view.texture_transforms.object(self.object).matrix_at(time);
        let mat = view.texture_transforms.material(self.material).matrix_at(time);
        let tex_c = texel_core::texture_transform::transform_uv(uv, tex, mat);
        vec![
            ("grid vertex".to_owned(), format!("i = {i}, j = {j} of {} x {}", self.m, self.n)),
            (
                "(u, v)".to_owned(),
                format!("({j} / {}, {i} / {}) = ({:.4}, {:.4})", self.n - 1, self.m - 1, uv[0], uv[1]),
            ),
            ("texC after transforms".to_owned(), format!("({:.4}, {:.4})", tex_c[0], tex_c[1])),
        ]
    }
}
