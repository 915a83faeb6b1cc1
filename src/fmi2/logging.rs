//! Logging through the importer's callback, by the categories declared in LogCategories.

use std::ffi::{CString, c_char, c_int, c_void};

use super::types::{CallbackFunctions, LoggerFn, Status};

/// A log category: its name in LogCategories and what it carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Every FMI function call (debug).
    Calls,
    /// Informational messages of the solver and the FMI layer.
    Solver,
    /// Warnings.
    Warning,
    /// Errors: the reason of every call that returns fmi2Error.
    Error,
}

/// The declared categories, in LogCategories order: (category, name, description, on by default).
pub const CATEGORIES: [(Category, &str, &str); 4] = [
    (Category::Calls, "logCalls", "Every FMI function call with its arguments (debug logging only)"),
    (Category::Solver, "logSolver", "Informational messages of the solver: substep retries, frame updates, setup (debug logging only)"),
    (Category::Warning, "logStatusWarning", "Warnings (always on unless switched off with fmi2SetDebugLogging)"),
    (Category::Error, "logStatusError", "The reason of every call that returns fmi2Error (always on unless switched off with fmi2SetDebugLogging)"),
];

/// The categories' names as C strings, in `CATEGORIES`' order.
pub const CATEGORY_CSTR: [&std::ffi::CStr; 4] = [c"logCalls", c"logSolver", c"logStatusWarning", c"logStatusError"];

impl Category {
    /// The category's place in `CATEGORIES`.
    pub fn index(self) -> usize {
        self as usize
    }
    pub fn name(self) -> &'static str {
        CATEGORIES[self.index()].1
    }
    pub fn by_name(name: &str) -> Option<Category> {
        CATEGORIES.iter().find(|c| c.1 == name).map(|c| c.0)
    }
}

/// The importer's logger, the instance name and which categories are on.
pub struct Logger {
    callback: Option<LoggerFn>,
    environment: *mut c_void,
    name: CString,
    enabled: [bool; 4],
}

impl Logger {
    /// Whether category `c` is switched on (`set_debug_logging`), whether or not there is a callback
    /// to pass its messages to (that is `enabled`).
    pub fn switched_on(&self, c: Category) -> bool {
        self.enabled[c.index()]
    }

    /// `functions` may be null (then nothing is logged).
    ///
    /// # Safety
    /// `functions`, when not null, points to a valid fmi2CallbackFunctions.
    pub unsafe fn new(functions: *const CallbackFunctions, name: &str, logging_on: bool) -> Logger {
        let (callback, environment) = match unsafe { functions.as_ref() } {
            Some(f) => (f.logger, f.component_environment),
            None => (None, std::ptr::null_mut()),
        };
        Logger { callback, environment, name: cstring(name), enabled: Self::defaults(logging_on) }
    }

    /// A logger that drops everything (tests).
    pub fn silent(name: &str) -> Logger {
        Logger { callback: None, environment: std::ptr::null_mut(), name: cstring(name), enabled: Self::defaults(false) }
    }

    fn defaults(logging_on: bool) -> [bool; 4] {
        [logging_on, logging_on, true, true]
    }

    /// Whether messages of category `cat` are passed to the importer: switched on, and a callback.
    pub fn enabled(&self, cat: Category) -> bool {
        self.callback.is_some() && self.enabled[cat.index()]
    }

    /// fmi2SetDebugLogging: no categories switches all of them.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [on; 4];
            return Ok(());
        }
        let mut cats = Vec::with_capacity(categories.len());
        for c in categories {
            match Category::by_name(c) {
                Some(cat) => cats.push(cat),
                None => {
                    let known: Vec<_> = CATEGORIES.iter().map(|c| c.1).collect();
                    return Err(format!("unknown log category '{c}' (declared: {})", known.join(", ")));
                }
            }
        }
        for cat in cats {
            self.enabled[cat.index()] = on;
        }
        Ok(())
    }

    /// Sends `msg` to the importer, as `logger(env, name, status, category, "%s", msg)`.
    pub fn log(&self, status: Status, cat: Category, msg: &str) {
        if !self.enabled(cat) {
            return;
        }
        if let Some(cb) = self.callback {
            let text = cstring(msg);
            // SAFETY: the importer gave us this callback for this purpose; every pointer passed is a
            // valid NUL-terminated string that outlives the call, and the format consumes one `%s`.
            unsafe {
                cb(
                    self.environment,
                    self.name.as_ptr(),
                    status as c_int,
                    CATEGORY_CSTR[cat.index()].as_ptr(),
                    c"%s".as_ptr(),
                    text.as_ptr() as *const c_char,
                );
            }
        }
    }

    pub fn error(&self, msg: &str) {
        self.log(Status::Error, Category::Error, msg);
    }
    pub fn info(&self, msg: &str) {
        self.log(Status::Ok, Category::Solver, msg);
    }
}

/// A C string of `s`, with any interior NUL replaced.
fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).unwrap_or_default()
}
