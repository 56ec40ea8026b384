//! Phones and small screens: below [`PHONE_WIDTH`] points the side panel
//! becomes a sheet that slides up over the bottom of the picture (a button
//! at the top opens and closes it), and every control in it is at least
//! [`TOUCH_SIZE`] points tall, the size a finger hits.

/// Narrower than this (points, CSS pixels on the web) is a phone.
pub const PHONE_WIDTH: f32 = 600.0;
/// The smallest control on a touch screen (Apple's and Google's guidance: 44 pt / 48 dp).
pub const TOUCH_SIZE: f32 = 44.0;

pub fn is_phone(width: f32) -> bool {
    width < PHONE_WIDTH
}

/// Makes every control `ui` adds at least [`TOUCH_SIZE`] tall and easy to hit.
pub fn touch_style(ui: &mut egui::Ui) {
    let spacing = ui.spacing_mut();
    spacing.interact_size = egui::vec2(TOUCH_SIZE, TOUCH_SIZE);
    spacing.button_padding = egui::vec2(12.0, 12.0);
    spacing.item_spacing = egui::vec2(10.0, 8.0);
    spacing.icon_width = 24.0;
    spacing.icon_width_inner = 14.0;
    spacing.slider_rail_height = 10.0;
    spacing.combo_height = 400.0;
}

/// Where the named controls were drawn this frame (points), for the page's
/// `texelLayout.controls` (the browser tests press them as a user would).
#[derive(Clone, Debug, Default)]
pub struct Controls(pub std::collections::BTreeMap<String, egui::Rect>);

fn controls_id() -> egui::Id {
    egui::Id::unique("texel_app::layout::controls")
}

/// Notes where control `name` is (see [`Controls`]).
pub fn mark(ui: &egui::Ui, name: &str, response: &egui::Response) {
    let rect = response.rect.intersect(ui.clip_rect());
    ui.ctx().data_mut(|data| {
        data.get_temp_mut_or_default::<Controls>(controls_id()).0.insert(name.to_owned(), rect);
    });
}

/// The controls marked since the last call (the frame's), and a fresh start.
pub fn take_controls(ctx: &egui::Context) -> Controls {
    ctx.data_mut(|data| data.remove_temp::<Controls>(controls_id())).unwrap_or_default()
}
