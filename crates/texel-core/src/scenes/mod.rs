//! What every topic's state is (the states themselves live in their topics'
//! folders, texel-topics): plain serde data that the app edits, links and
//! the CLI's `--set path=value` change, and the renderer reads.
//! [`SceneState`] is what a state type implements; [`AnyState`] is the
//! same state behind `dyn`, which the model holds and the scenes hand out,
//! so that the JSON round trip, the one assignment engine, reset and the
//! panels' facets are written once, not per topic.

use crate::camera::OrbitCamera;
use crate::d3d12_sampler::SamplerDesc;
use crate::state::{LitView, StateError, from_partial_json};
use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::Value;
use std::any::Any;

/// A scene's state. The defaults are the book's values; the facets let a
/// panel edit the camera, sampler, lights, materials or texture transforms
/// without knowing which scene it is.
pub trait SceneState: Default + Clone + PartialEq + Serialize + DeserializeOwned + 'static {
    /// Brings values a link or a JSON file may carry back into range (the
    /// camera's clamps, slider ranges). Lit scenes clamp their camera.
    fn sanitize(&mut self) {
        if let Some(view) = self.lit_view_mut() {
            view.sanitize();
        }
    }
    /// The camera, sampler, lights and texture transforms of a lit scene.
    fn lit_view(&self) -> Option<&LitView> {
        None
    }
    fn lit_view_mut(&mut self) -> Option<&mut LitView> {
        None
    }
    fn camera_mut(&mut self) -> Option<&mut OrbitCamera> {
        self.lit_view_mut().map(|view| &mut view.camera)
    }
    fn sampler_mut(&mut self) -> Option<&mut SamplerDesc> {
        self.lit_view_mut().map(|view| &mut view.sampler)
    }
}

/// `lit_view` / `lit_view_mut` of a [`SceneState`] whose `view` field is
/// its [`LitView`]: `lit_view_facets!();` inside the impl.
#[macro_export]
macro_rules! lit_view_facets {
    () => {
        fn lit_view(&self) -> Option<&$crate::state::LitView> {
            Some(&self.view)
        }
        fn lit_view_mut(&mut self) -> Option<&mut $crate::state::LitView> {
            Some(&mut self.view)
        }
    };
}

/// A [`SceneState`] behind `dyn`: every state type has it.
pub trait AnyState {
    /// The whole state as JSON (what `texel state` prints and links carry).
    fn to_json(&self) -> Value;
    /// Replaces the state from JSON naming some or all of its fields (the
    /// rest keep the scene's defaults), sanitised; refused JSON keeps the old state.
    fn set_json(&mut self, value: Value) -> Result<(), StateError>;
    /// Back to the book's values.
    fn reset(&mut self);
    /// `path=value` assignments (`camera.radius=4`), with
    /// [`crate::state::apply_assignments`]' checks: each step must still be
    /// a valid state, a bad one is refused with its reason (naming the
    /// fields there are) and the state stays as it was. Sanitised after.
    fn assign(&mut self, assignments: &[&str]) -> Result<(), StateError>;
    /// A copy of the state.
    fn clone_box(&self) -> Box<dyn AnyState>;
    /// Whether `other` is the same type and the same values.
    fn same_as(&self, other: &dyn AnyState) -> bool;
    /// Takes `other`'s values where it is the same type; returns whether it was.
    fn copy_from(&mut self, other: &dyn AnyState) -> bool;
    fn lit_view(&self) -> Option<&LitView>;
    fn lit_view_mut(&mut self) -> Option<&mut LitView>;
    fn camera_mut(&mut self) -> Option<&mut OrbitCamera>;
    fn sampler_mut(&mut self) -> Option<&mut SamplerDesc>;
    /// The concrete state, for a scene's own options panel.
    fn as_any_mut(&mut self) -> &mut dyn Any;
    fn as_any(&self) -> &dyn Any;
}

impl<T: SceneState> AnyState for T {
    fn to_json(&self) -> Value {
        default_json_of(self)
    }
    fn set_json(&mut self, value: Value) -> Result<(), StateError> {
        let mut state: T = from_partial_json(value)?;
        state.sanitize();
        *self = state;
        Ok(())
    }
    fn reset(&mut self) {
        *self = T::default();
    }
    fn assign(&mut self, assignments: &[&str]) -> Result<(), StateError> {
        let mut state = crate::state::apply_assignments(self, assignments)?;
        state.sanitize();
        *self = state;
        Ok(())
    }
    fn clone_box(&self) -> Box<dyn AnyState> {
        Box::new(self.clone())
    }
    fn same_as(&self, other: &dyn AnyState) -> bool {
        other.as_any().downcast_ref::<T>().is_some_and(|other| other == self)
    }
    fn copy_from(&mut self, other: &dyn AnyState) -> bool {
        match other.as_any().downcast_ref::<T>() {
            Some(other) => {
                self.clone_from(other);
                true
            }
            None => false,
        }
    }
    fn lit_view(&self) -> Option<&LitView> {
        SceneState::lit_view(self)
    }
    fn lit_view_mut(&mut self) -> Option<&mut LitView> {
        SceneState::lit_view_mut(self)
    }
    fn camera_mut(&mut self) -> Option<&mut OrbitCamera> {
        SceneState::camera_mut(self)
    }
    fn sampler_mut(&mut self) -> Option<&mut SamplerDesc> {
        SceneState::sampler_mut(self)
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}

/// `state` as JSON; a state that cannot be written (it always can: plain
/// data) gives `null` rather than a panic.
fn default_json_of<T: Serialize>(state: &T) -> Value {
    serde_json::to_value(state).unwrap_or_default()
}

/// The default state of `T` as JSON (a scene entry's `default_state`).
pub fn default_json<T: SceneState>() -> Value {
    default_json_of(&T::default())
}
