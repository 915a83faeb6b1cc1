//! The step loop allocates nothing once warm (issues 2 and 4: "no allocation in the step loop"):
//! a counting global allocator around `Scene::advance`, for the default reduced model (dense K̂), frames
//! updated every step. The full FE model's sparse path allocates inside faer's numeric sparse LU
//! (about 31 allocations per factorization, measured with this allocator), so there only the steps
//! that keep the factorization (`dynamics::REFACTOR_CONTRACTION`), nearly all of them, must allocate
//! nothing.

use flexblade::scene::{Inputs, Scene, SceneConfig};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn a_warm_step_does_not_allocate() {
    for (name, cfg) in [("fixed-fixed 3+12", SceneConfig::default()), ("fixed-free 9+12", SceneConfig { reduction: flexblade::scene::Reduction::FixedFree, ..SceneConfig::full_fe() })] {
        let mut s = Scene::new(&cfg).unwrap();
        // Warm-up (work storage reaches its size), through the start of the load.
        for _ in 0..50 {
            s.advance(cfg.dt, &Inputs::default()).unwrap();
        }
        let before = ALLOCS.load(Ordering::Relaxed);
        for _ in 0..200 {
            s.advance(cfg.dt, &Inputs::default()).unwrap();
        }
        let n = ALLOCS.load(Ordering::Relaxed) - before;
        assert_eq!(n, 0, "{name}: {n} allocations in 200 steps");
    }
    a_full_model_step_that_keeps_its_factorization_does_not_allocate();
}

/// Called from the one test of this file: the counter is global, and tests run in parallel threads.
fn a_full_model_step_that_keeps_its_factorization_does_not_allocate() {
    let cfg = SceneConfig::full_fe();
    let mut s = Scene::new(&cfg).unwrap();
    for _ in 0..50 {
        s.advance(cfg.dt, &Inputs::default()).unwrap();
    }
    let mut kept = 0;
    for k in 0..200 {
        let (a0, f0) = (ALLOCS.load(Ordering::Relaxed), s.system().factorizations);
        s.advance(cfg.dt, &Inputs::default()).unwrap();
        let (n, f) = (ALLOCS.load(Ordering::Relaxed) - a0, s.system().factorizations - f0);
        if f == 0 {
            kept += 1;
            assert_eq!(n, 0, "step {k} kept its factorization and allocated {n} times");
        }
    }
    assert!(kept >= 180, "only {kept} of 200 steps kept the factorization");
}
