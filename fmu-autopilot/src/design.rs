//! The loop design, done once at initialization: the frequency analysis of section 4
//! of the paper's linear loop (`loop_analysis`, on `polynomial`), the same for the loop
//! as implemented (`implemented_loop`) and with the wave filter in it (`wave_loop`),
//! when those continuous-time figures hold for the sampled controller
//! (`sampling_bound`), and the parameter configuration rules of section 5
//! (`auto_tune`). Nothing here runs per sample; the sampled controller is `sampled`.

pub mod auto_tune;
pub mod implemented_loop;
pub mod loop_analysis;
pub mod polynomial;
pub mod sampling_bound;
pub mod wave_loop;
