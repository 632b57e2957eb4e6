//! swatch-core's one integration-test binary: checks that need tools outside the crate
//! (the Khronos glTF validator, MaterialX). Each module skips where its tool is missing and
//! fails where it is demanded (`swatch_testkit`: `CI=true`, `SWATCH_REQUIRE`).

mod exports;
