//! Chapter 19, Normal Mapping: the book's NormalMap demo.

pub mod normal_map;
