//! A network compiled by this crate's build.rs (`snnc::Compiler`), stepped in place:
//! `cargo run --release -p snnc-examples --example oscillator_build_rs`.

include!(concat!(env!("OUT_DIR"), "/oscillator.rs"));

fn main() {
    let mut net = oscillator::Network::boxed();
    for k in 1..=2000 {
        net.step();
        if k % 250 == 0 {
            let [x, y] = *net.probe_state();
            println!("t = {:.2} s  state = ({x:+.3}, {y:+.3})", net.time());
        }
    }
}
