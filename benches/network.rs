//! Criterion benches of the discrete network (placeholder until the solver benches land).
use criterion::{Criterion, criterion_group, criterion_main};
fn benches(_c: &mut Criterion) {}
criterion_group!(network, benches);
criterion_main!(network);
