//! How an edition states its entry points once and exports them for any model.
//!
//! An edition writes each of its C functions once, inside [`entry_points!`](crate::entry_points),
//! as an `unsafe extern "C"` function with the standard's name, C signature and body. The
//! macro makes each a function generic over the model (`fmi2DoStep::<M>`, for tests and tools
//! that drive several models in one process) and defines the edition's export macro
//! (`export_fmi2!(Model)`), which gives a cdylib the same functions, unmangled, for one model.
//! A Rust macro rather than a file of forwarders: the signatures are not written twice, and
//! the compiler checks that every export matches its function.

/// `entry_points! { $ export_name, module, edition; fn... }`: see the [module](self). The
/// leading `$` is handed through to the export macro it defines (a `macro_rules!` cannot
/// spell `$` in the macro it writes otherwise); the exports go into a module `module` of the
/// caller, so that Rust code (tests, benchmarks) can call them by name too.
#[doc(hidden)]
#[macro_export]
// `$d crate` is `$crate` of the export macro this one writes: clippy reads it as `crate`.
#[allow(clippy::crate_in_macro_def)]
macro_rules! entry_points {
    ($d:tt $export:ident, $module:ident, $edition:ident; $(
        $(#[$meta:meta])*
        pub unsafe extern "C" fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? $body:block
    )*) => {
        $(
            $(#[$meta])*
            pub unsafe extern "C" fn $name<M: FmuModel>($($arg: $ty),*) $(-> $ret)? $body
        )*

        /// Exports this edition's functions under the standard's names for one model, from
        /// the module level of the crate that calls it, once per library (`export_fmu!` calls
        /// both editions').
        #[macro_export]
        macro_rules! $export {
            ($d model:ty) => {
                #[allow(non_snake_case, unused_imports)]
                pub mod $module {
                    use super::*;
                    use $d crate::$edition::types::*;
                    use ::std::ffi::c_char;
                    $(
                        $(#[$meta])*
                        #[no_mangle]
                        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                            $d crate::$edition::api::$name::<$d model>($($arg),*)
                        }
                    )*
                }
            };
        }
    };
}
