//! mobot: programming teams of mobile robots that move large objects together.
pub use mobot_core as core;
