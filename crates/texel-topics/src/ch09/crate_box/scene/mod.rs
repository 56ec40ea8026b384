//! The book's Crate demo (chapter 9): a lit unit box with a wood texture;
//! with a student's code in the state, the shader exercises' Crate (`fireball`).

pub mod fireball;
pub mod rendered;

use crate::ch09::crate_box::CrateState;
use glam::Mat4;
use std::sync::Arc;
use texel_core::geometry::create_subdivided_box;
use texel_core::lecture::code_path::Demo;
use texel_core::words::book_text::BookText;
use texel_render::caps::{Animated, BookNotes, StudentCode};
use texel_render::context::GpuContext;
use texel_render::error::RenderError;
use texel_render::lit::GpuMesh;
use texel_render::lit_world::{LitWorld, WorldFrame, WorldMaterial, WorldObject};
use texel_render::material_texture::TextureSource;
use texel_render::scene::{Caps, FrameInfo, GoldenState, Goldens, Scene, SceneEntry};
use texel_render::student_shader::ShaderError;
use texel_render::target::RenderTarget;

use crate::ch09::crate_box::TEXTURE_SIZE as CRATE_TEXTURE_SIZE;
const LINKS: &[(&str, &str)] = &[("box", "wood_crate")];

/// The front face up close, the texture magnified ~10x: point shows square
/// texels, linear blends them (the lecture's magnification slide).
const MAGNIFIED: [&str; 4] = [
    "texture_transforms.objects.box.scale=[0.08,0.08]",
    "camera.radius=1.2",
    "camera.phi=1.5708",
    "camera.theta=4.7124",
];

pub const ENTRY: SceneEntry = SceneEntry {
    name: super::ID,
    create: |gpu| Ok(Box::new(CrateScene::new(gpu)?)),
    default_state: texel_core::scenes::default_json::<CrateState>,
    shader_source: texel_render::lit::chapter_9_source,
    demo: Demo::Crate,
    goldens: Goldens::new(&[
        GoldenState::new("default", &[]),
        GoldenState::new("srgb-correct", &["colour_space=srgb_correct"]),
        GoldenState::new("split-view", &["split_view=true", "sampler.filter=MIN_MAG_MIP_LINEAR"]),
        GoldenState::new(
            "point-magnified",
            &["sampler.filter=MIN_MAG_MIP_POINT", MAGNIFIED[0], MAGNIFIED[1], MAGNIFIED[2], MAGNIFIED[3]],
        ),
        GoldenState::new(
            "linear-magnified",
            &["sampler.filter=MIN_MAG_MIP_LINEAR", MAGNIFIED[0], MAGNIFIED[1], MAGNIFIED[2], MAGNIFIED[3]],
        ),
        GoldenState::new(
            "tiled-clamp",
            &["texture_transforms.objects.box.scale=[3,3]", "sampler.address_u=clamp", "sampler.address_v=clamp"],
        ),
        GoldenState::new("render-to-texture", &["render_to_texture=true"]),
        GoldenState::new(
            "tiled-wrap-linear",
            &["texture_transforms.objects.box.scale=[3,3]", "sampler.filter=MIN_MAG_MIP_LINEAR"],
        ),
    ]),
};

pub struct CrateScene {
    state: CrateState,
    world: LitWorld,
    wood: TextureSource,
    /// The coloured chain the box shows while `coloured_mips` is on, made when first asked for.
    coloured: Option<TextureSource>,
    /// The colours the world's coloured chain has, while it shows it.
    showing_coloured: Option<Vec<[u8; 3]>>,
    /// The render-to-texture pass, made when first asked for.
    rendered: Option<rendered::RenderedTexture>,
    /// The box shows the rendered texture, read in this colour space (sRGB-correct or not).
    showing_rendered: Option<bool>,
    /// Made when the state first holds a student's code.
    fireball: Option<fireball::Fireball>,
    /// `world` is the shader exercises' Crate (the book's is parked in `fireball`).
    showing_fireball: bool,
}

impl CrateScene {
    pub fn new(gpu: &GpuContext) -> Result<Self, RenderError> {
        let state = CrateState::default();
        let wood = TextureSource::Image(Arc::new(texel_core::procedural::wood_crate(CRATE_TEXTURE_SIZE)?));
        let world = LitWorld::new(
            gpu,
            "crate",
            // CreateBox(1, 1, 1, 3): 1,152 vertices.
            vec![GpuMesh::new(
                gpu,
                &texel_render::gpu::label("crate", "box"),
                &create_subdivided_box(1.0, 1.0, 1.0, 3),
            )],
            vec![WorldMaterial { name: "wood_crate", texture: wood.clone(), normal_map: None }],
            vec![WorldObject { name: "box", mesh: 0, material: 0, world_from_object: Mat4::IDENTITY }],
        );
        Ok(Self {
            state,
            world,
            wood,
            coloured: None,
            showing_coloured: None,
            rendered: None,
            showing_rendered: None,
            fireball: None,
            showing_fireball: false,
        })
    }
}

impl CrateScene {
    /// The box's texture as the state says: the wood, or the coloured chain
    /// (exercise 9.2). A file the user opened stays until the switch changes.
    fn follow_texture(&mut self, gpu: &GpuContext) {
        if self.follow_rendered(gpu) {
            return;
        }
        let same = match &self.showing_coloured {
            Some(colours) => self.state.coloured_mips && *colours == self.state.mip_colours,
            None => !self.state.coloured_mips,
        };
        if same {
            return;
        }
        let wanted = self.state.coloured_mips.then(|| self.state.mip_colours.clone());
        if let Some(colours) = &wanted {
            self.coloured = coloured_chain(gpu, colours)
                .inspect_err(|err| log::error!("the coloured mip chain could not be made: {err}"))
                .ok();
        }
        self.showing_coloured = wanted;
        let texture = if self.showing_coloured.is_some() { self.coloured.clone() } else { Some(self.wood.clone()) };
        if let Some(texture) = texture {
            self.set_box_texture(texture);
        }
    }

    /// The box's texture on both Crates, the one on screen and the one parked.
    fn set_box_texture(&mut self, texture: TextureSource) {
        if let Some(fireball) = &mut self.fireball {
            fireball.parked.set_texture(0, texture.clone());
        }
        self.world.set_texture(0, texture);
    }

    /// The rendered texture on the box while the state asks for it (made
    /// the first time); true while it is shown. Turned off, the coloured
    /// chain's or the wood's rule puts the box's texture back.
    fn follow_rendered(&mut self, gpu: &GpuContext) -> bool {
        if !self.state.render_to_texture {
            if self.showing_rendered.take().is_some() {
                // Something the coloured-chain rule did not show, so that it puts its texture back.
                self.showing_coloured = if self.state.coloured_mips { None } else { Some(Vec::new()) };
            }
            return false;
        }
        if self.rendered.is_none() {
            match rendered::RenderedTexture::new(gpu, self.wood.clone()) {
                Ok(made) => self.rendered = Some(made),
                Err(err) => {
                    log::error!("the render-to-texture pass could not be made: {err}");
                    return false;
                }
            }
        }
        let srgb = self.state.view.colour_space.is_srgb();
        if self.showing_rendered != Some(srgb)
            && let Some(rendered) = &self.rendered
        {
            let source = rendered.source(&self.state.view);
            self.set_box_texture(source);
            self.showing_rendered = Some(srgb);
        }
        true
    }

    /// The world on screen: the shader exercises' Crate while the state
    /// holds a student's code (made the first time), else the book's.
    fn follow_code(&mut self, gpu: &GpuContext) {
        let wanted = !self.state.shader.trim().is_empty();
        if wanted && self.fireball.is_none() {
            match fireball::Fireball::new(gpu, self.wood.clone()) {
                Ok(made) => self.fireball = Some(made),
                Err(err) => log::error!("the shader exercises' Crate could not be made: {err}"),
            }
        }
        let Some(fireball) = &mut self.fireball else { return };
        if wanted != self.showing_fireball {
            std::mem::swap(&mut self.world, &mut fireball.parked);
            self.showing_fireball = wanted;
        }
        if wanted {
            fireball.slot.follow(gpu, &mut self.world, &self.state.shader);
        }
    }
}

/// The coloured chain of `colours` (`texel_core::lab::coloured_mips_with`), as large as the wood, uploaded with its own levels.
fn coloured_chain(gpu: &GpuContext, colours: &[[u8; 3]]) -> Result<TextureSource, RenderError> {
    let chain = texel_core::lab::coloured_mips_with(CRATE_TEXTURE_SIZE, colours)?;
    let label = texel_render::gpu::label("crate", "coloured_mips");
    let texture = texel_render::gpu::upload_chain(gpu, &label, &chain.levels, false)
        .ok_or_else(|| RenderError::Shader("the coloured chain has no levels".to_owned()))?;
    Ok(TextureSource::Stored(texel_render::sampling::SampledTexture::new(&texture, &label)))
}

impl Scene for CrateScene {
    texel_render::scene_state!(state);

    fn caps(&mut self) -> Caps<'_> {
        Caps::of(self).lit().files().book().animated().student().into()
    }

    fn render(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        frame: FrameInfo,
    ) {
        self.follow_code(gpu);
        self.follow_texture(gpu);
        if self.showing_rendered.is_some()
            && let Some(rendered) = &mut self.rendered
        {
            // Pass 1 into the texture; pass 2, the screen, samples it.
            rendered.draw(gpu, encoder, &self.state.view, frame.time);
        }
        self.world.render(gpu, encoder, target, &WorldFrame::new(&self.state.view, frame.time));
    }
}

impl Animated for CrateScene {
    /// A student's code may read the clock; the book's Crate moves only by its texture transform.
    fn is_animated(&self) -> bool {
        !self.state.shader.trim().is_empty() || self.state.view.texture_transforms.is_animated()
    }
}

impl StudentCode for CrateScene {
    fn student_code(&self) -> Option<(&str, Result<&str, &ShaderError>)> {
        if !self.showing_fireball {
            return None;
        }
        self.fireball.as_ref().and_then(|fireball| fireball.slot.status())
    }
}

texel_render::lit_scene!(CrateScene, LINKS, ENTRY.demo, code: code_facts, follow: follow_state);

/// The world and the box's texture as the state says (what a frame takes up first).
fn follow_state(scene: &mut CrateScene, gpu: &GpuContext) {
    scene.follow_code(gpu);
    scene.follow_texture(gpu);
}

/// The Crate's code facts: the box's texture, or with render to texture
/// on, the texture the first pass draws into (as the state says, drawn yet or not).
fn code_facts(scene: &CrateScene) -> Option<texel_core::lecture::code_path::CodeFacts> {
    let mut facts = texel_render::caps::lit_code_facts(scene)?;
    if scene.state.render_to_texture {
        // The wood the first pass samples (heap slot 0 of 2), and the texture it draws into.
        let wood = texel_core::lecture::code_path::TextureFacts { heap_size: 2, ..facts.texture.clone() };
        facts.first_pass = Some(wood);
        facts.texture = rendered::facts(scene.state.view.colour_space.is_srgb());
    }
    Some(facts)
}

texel_render::lit_files!(CrateScene);

impl BookNotes for CrateScene {
    fn book_notes(&self, text: &'static BookText) -> Vec<&'static str> {
        vec![text.follows_book]
    }

    fn sampler_note(&self, text: &'static BookText) -> Option<&'static str> {
        Some(text.crate_sampler_note)
    }
}
