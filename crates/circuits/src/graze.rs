//! `(graze)` (section 5.2): being written (issue 4).
