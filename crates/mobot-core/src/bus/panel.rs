//! Push-buttons and multi-coloured LEDs on top of the robot, for talking to the researcher when
//! the robot runs untethered (section 6.2.3).

use super::ErrorType;
use crate::units::{ButtonId, LedId};

/// An LED colour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
///
/// Report: section 6.2.3 (multi-colored LEDs).
pub enum Color {
    /// Dark.
    #[default]
    Off,
    /// Red.
    Red,
    /// Green.
    Green,
    /// Yellow.
    Yellow,
    /// Blue.
    Blue,
}

impl Color {
    /// Every colour, in order.
    pub const ALL: [Color; 5] = [
        Color::Off,
        Color::Red,
        Color::Green,
        Color::Yellow,
        Color::Blue,
    ];

    /// The colour's lower-case name ("off", "red", ...).
    pub const fn name(self) -> &'static str {
        match self {
            Color::Off => "off",
            Color::Red => "red",
            Color::Green => "green",
            Color::Yellow => "yellow",
            Color::Blue => "blue",
        }
    }

    /// The colour called `name`, if there is one.
    pub fn from_name(name: &str) -> Option<Color> {
        Color::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// The push-buttons.
///
/// Report: section 6.2.3 (action cues).
pub trait Buttons: ErrorType {
    /// How many buttons there are.
    fn button_count(&self) -> u8;
    /// Whether button `id` is held down now.
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, Self::Error>;
}

/// The LEDs.
///
/// Report: section 6.2.3.
pub trait Leds: ErrorType {
    /// How many LEDs there are.
    fn led_count(&self) -> u8;
    /// Lights LED `id` in `color`.
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), Self::Error>;
}

impl<T: Buttons + ?Sized> Buttons for &mut T {
    fn button_count(&self) -> u8 {
        T::button_count(self)
    }
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, Self::Error> {
        T::is_pressed(self, id)
    }
}

impl<T: Leds + ?Sized> Leds for &mut T {
    fn led_count(&self) -> u8 {
        T::led_count(self)
    }
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), Self::Error> {
        T::set_led(self, id, color)
    }
}
