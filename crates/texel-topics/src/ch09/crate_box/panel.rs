//! The Crate scene's own option: the box's texture, the book's wood or the
//! coloured mip chain (exercise 9.2).

use crate::ch09::crate_box::CrateState;

pub const PANEL: texel_ui::panel::OptionsPanel = texel_ui::panel::OptionsPanel {
    show: |ui, options, _files| {
        let Some(state) = options.downcast_mut::<CrateState>() else { return false };
        let words = super::words::ui();
        texel_ui::widgets::section(ui, words.texture_title, |ui| {
            ui.radio_value(&mut state.coloured_mips, false, words.texture_wood);
            ui.radio_value(&mut state.coloured_mips, true, words.texture_coloured);
            if state.coloured_mips {
                ui.horizontal_wrapped(|ui| {
                    for (level, colour) in state.mip_colours.iter_mut().enumerate() {
                        let label = ui.monospace(format!("L{level}"));
                        ui.color_edit_button_srgb(colour).labelled_by(label.id);
                    }
                });
            }
            ui.checkbox(&mut state.render_to_texture, words.texture_rendered);
            ui.weak(words.texture_note);
        });
        true
    },
    opens_files: false,
};
