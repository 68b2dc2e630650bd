//! OWNER: simulation helper.
