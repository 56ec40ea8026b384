//! What a scene offers besides its state and its picture, each an optional
//! capability: the texel inspector, hover rows, opening files, the pointer
//! (a drag the scene takes, walking), the lit world, the book's notes,
//! texts over the picture, its own animation, the code path's facts, its
//! own options for a panel, fitting a state to what it shows.
//!
//! A scene names the ones it has in [`crate::Scene::caps`]
//! (`Caps::of(self).inspect().files().into()`, `crate::scene::Caps`); each
//! is checked at compile time (the scene must implement the trait), and a
//! caller takes one at a time (`scene.caps().inspect()`), since each
//! borrows the whole scene. This module names no scene and not the
//! `Scene` trait: `scene.rs` builds on it.

use std::any::Any;

use texel_core::inspect::{INSPECT_MODES, Report};
use texel_core::lecture::code_path::{CodeFacts, Demo};
use texel_core::words::book_text::BookText;

use crate::context::GpuContext;
use crate::error::RenderError;
use crate::inspect_pass::{InspectFrame, PendingPixel};
use crate::lit_world::LitWorld;
use crate::opened::Opened;
use texel_core::state::LitView;

/// A text the app draws over the picture (the five-up view's mode names).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Centre of the text, in 0..1 of the target's width and height.
    pub at: [f32; 2],
    pub text: String,
}

/// The files a scene opens: a file dialog's `accept` list.
pub const IMAGE_FILES: &str = ".png,.jpg,.jpeg,.dds";

/// The texel inspector on the scene's pixels.
pub trait Inspect {
    /// Whether the inspector can inspect now (a lit world whose shader has the pass).
    fn can_inspect(&self) -> bool {
        true
    }
    /// Starts inspecting `pixel` of a picture of `size` just rendered at
    /// `time`: the words come back asynchronously.
    fn inspect_pixel(&mut self, gpu: &GpuContext, size: (u32, u32), pixel: [u32; 2], time: f32)
    -> Option<PendingPixel>;
    /// The report once the words are back: `Ok(None)` where nothing was drawn.
    fn inspection_report(
        &self,
        pending: &PendingPixel,
        words: &[[u32; 4]; INSPECT_MODES],
    ) -> Result<Option<Report>, RenderError>;
}

/// Rows (name, value) about what is under the cursor at `at` (0..1 across
/// the picture, top-left origin), shown over the picture.
pub trait Hover {
    fn hover(&self, at: [f32; 2], aspect: f32, time: f32) -> Vec<(String, String)>;
}

/// Files the user opens: picked, dropped or fetched.
pub trait OpenFiles {
    /// The file dialog's `accept` list (".dds" or [`IMAGE_FILES`]).
    fn accepted_files(&self) -> &'static str;
    /// Opens a file (`name` for messages and to tell the format); returns
    /// what was done, as facts the app words in its language. On an error
    /// the scene keeps what it had.
    fn open_file(&mut self, gpu: &GpuContext, name: &str, bytes: Vec<u8>) -> Result<Opened, RenderError>;
}

/// The pointer and keys in the picture, where the scene takes them instead of the orbit camera.
pub trait Pointer {
    /// A drag from `from` to `to`, 0..1 across a picture of `size` points,
    /// `start` on its first frame. Returns whether the scene used it.
    fn drag(&mut self, _from: [f32; 2], _to: [f32; 2], _size: [f32; 2], _start: bool) -> bool {
        false
    }
    /// W/S and A/D held (-1..1) for `seconds`. Returns whether it walked.
    fn walk(&mut self, _forward: f32, _right: f32, _seconds: f32) -> bool {
        false
    }
}

/// What the panel says of the scene's fidelity, in the words of `text`.
pub trait BookNotes {
    /// Which source it follows (the book's demo, or the slide where it differs) and what is easy to miss.
    fn book_notes(&self, text: &'static BookText) -> Vec<&'static str>;
    /// A note the sampler panel shows (the Crate's gsamLinear is pointWrap).
    fn sampler_note(&self, _text: &'static BookText) -> Option<&'static str> {
        None
    }
}

/// The scene's own texts over a picture of `width` x `height` pixels:
/// numbers and identifiers only, the same in every language.
pub trait Overlay {
    fn labels(&self, width: u32, height: u32) -> Vec<Label>;
}

/// A picture that changes with time beyond its texture transforms (the waves, an orbiting light).
pub trait Animated {
    fn is_animated(&self) -> bool;
}

/// A scene that draws a student's WGSL (the shader exercises): how the
/// code it was last given fared. While it fails, the scene keeps drawing
/// with the last code that worked.
pub trait StudentCode {
    /// The code (the state's) and its functions as HLSL, or where it
    /// fails; `None` while the scene draws no student code.
    fn student_code(&self) -> Option<(&str, Result<&str, &crate::student_shader::ShaderError>)>;
}

/// What the lecture's D3D12 code path shows with live values.
pub trait Code {
    /// Makes what the scene shows follow its state (the textures and views a
    /// frame would take up first), so that the facts are the state's before
    /// any frame is drawn: `texel code`, the panel and the checks all call it.
    fn follow_state(&mut self, _gpu: &GpuContext) {}

    fn code_facts(&self) -> Option<CodeFacts>;
}

/// The scene's own options for its panel, where they are not just its state (the DDS viewer's file).
pub trait Options {
    fn options(&mut self) -> &mut dyn Any;
}

/// Fits a state just taken to what the scene shows (the DDS viewer's mip to its file).
pub trait FitState {
    fn fit_state(&mut self);
}

/// A scene drawn by a [`LitWorld`]: its materials and textures, the texel
/// inspector on its objects ([`Inspect`] comes with it), images opened onto
/// its first material ([`lit_files!`](crate::lit_files)).
pub trait Lit {
    fn world(&self) -> &LitWorld;
    /// The lit view it draws (its state's).
    fn view(&self) -> &LitView;
    fn world_mut(&mut self) -> &mut LitWorld;
    /// (object, material) name pairs for the texture-transform panel.
    fn transform_links(&self) -> &'static [(&'static str, &'static str)] {
        &[]
    }
    /// The book's demo whose project its D3D12 code goes into.
    fn demo(&self) -> Demo;
    /// The frame it draws at `time` into a picture of `aspect`, as the
    /// inspector draws it again: by default its orbit camera and three lights.
    fn inspect_frame(&self, aspect: f32, time: f32) -> Option<InspectFrame> {
        let view = self.view();
        Some(InspectFrame {
            view: view.clone(),
            clip_from_world: view.camera.clip_from_world(aspect),
            eye: view.camera.eye(),
            lights: texel_core::lighting::three_point_rig(view.light_strengths),
            time,
        })
    }
}

impl<S: Lit> Inspect for S {
    fn can_inspect(&self) -> bool {
        self.world().can_inspect()
    }

    fn inspect_pixel(
        &mut self,
        gpu: &GpuContext,
        size: (u32, u32),
        pixel: [u32; 2],
        time: f32,
    ) -> Option<PendingPixel> {
        let frame = self.inspect_frame(size.0 as f32 / size.1.max(1) as f32, time)?;
        self.world_mut().inspect(gpu, size, pixel, &frame)
    }

    fn inspection_report(
        &self,
        pending: &PendingPixel,
        words: &[[u32; 4]; INSPECT_MODES],
    ) -> Result<Option<Report>, RenderError> {
        self.world().report(pending, words)
    }
}

/// [`OpenFiles`] for a [`Lit`] scene: a PNG, JPEG or DDS file becomes its
/// first material's diffuse map. `texel_render::lit_files!(TheScene);`
#[macro_export]
macro_rules! lit_files {
    ($scene:ty) => {
        impl $crate::caps::OpenFiles for $scene {
            fn accepted_files(&self) -> &'static str {
                $crate::caps::IMAGE_FILES
            }

            fn open_file(
                &mut self,
                gpu: &$crate::context::GpuContext,
                name: &str,
                bytes: Vec<u8>,
            ) -> Result<$crate::opened::Opened, $crate::error::RenderError> {
                $crate::caps::Lit::world_mut(self).open_colour_file(0, name, bytes, gpu)
            }
        }
    };
}

/// [`Lit`] and [`Code`] for a scene whose fields `state.view` and `world`
/// are its view and its lit world (the book's chapter 9 demos):
/// `texel_render::lit_scene!(TheScene, LINKS, ENTRY.demo);`
#[macro_export]
macro_rules! lit_scene {
    ($scene:ty, $links:expr, $demo:expr) => {
        $crate::lit_scene!($scene, $links, $demo, code: $crate::caps::lit_code_facts);
    };
    // A scene whose code facts are its own function's (which may start from `lit_code_facts`).
    ($scene:ty, $links:expr, $demo:expr, code: $code:path) => {
        $crate::lit_scene!($scene, $links, $demo, code: $code, follow: $crate::caps::follows_already);
    };
    // ... and which takes up its state's textures with `$follow(self, gpu)` before the facts are read.
    ($scene:ty, $links:expr, $demo:expr, code: $code:path, follow: $follow:path) => {
        impl $crate::caps::Lit for $scene {
            fn view(&self) -> &texel_core::state::LitView {
                &self.state.view
            }

            fn transform_links(&self) -> &'static [(&'static str, &'static str)] {
                $links
            }

            fn world(&self) -> &$crate::lit_world::LitWorld {
                &self.world
            }

            fn world_mut(&mut self) -> &mut $crate::lit_world::LitWorld {
                &mut self.world
            }

            fn demo(&self) -> texel_core::lecture::code_path::Demo {
                $demo
            }
        }

        impl $crate::caps::Code for $scene {
            fn follow_state(&mut self, gpu: &$crate::context::GpuContext) {
                $follow(self, gpu)
            }

            fn code_facts(&self) -> Option<texel_core::lecture::code_path::CodeFacts> {
                $code(self)
            }
        }
    };
}

/// For a scene whose textures follow its state as soon as it changes: nothing to take up.
pub fn follows_already<S: ?Sized>(_scene: &mut S, _gpu: &GpuContext) {}

/// A [`Lit`] scene's code facts: its first material's texture, its materials in heap order.
pub fn lit_code_facts<S: Lit + ?Sized>(scene: &S) -> Option<CodeFacts> {
    let view = scene.view();
    let world = scene.world();
    Some(CodeFacts {
        demo: scene.demo(),
        texture: world.texture_facts(0, view)?,
        materials: world.material_names(),
        normal_map: None,
        first_pass: None,
    })
}

/// [`Inspect`] for a scene whose `start_inspection(gpu, size,
/// pixel)` and `report(pending, words)` do the work:
/// `texel_render::inspectable!(TheScene);`.
#[macro_export]
macro_rules! inspectable {
    ($scene:ty) => {
        impl $crate::caps::Inspect for $scene {
            fn inspect_pixel(
                &mut self,
                gpu: &$crate::context::GpuContext,
                size: (u32, u32),
                pixel: [u32; 2],
                _time: f32,
            ) -> Option<$crate::inspect_pass::PendingPixel> {
                self.start_inspection(gpu, size, pixel)
            }

            fn inspection_report(
                &self,
                pending: &$crate::inspect_pass::PendingPixel,
                words: &[[u32; 4]; texel_core::inspect::INSPECT_MODES],
            ) -> Result<Option<texel_core::inspect::Report>, $crate::error::RenderError> {
                self.report(pending, words)
            }
        }
    };
}
