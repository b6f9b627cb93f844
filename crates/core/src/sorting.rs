//! One stable sort for the whole crate. Every `slice::sort_by` with its own closure
//! and element type is a separate copy of the standard library's stable sort (some
//! 2–4 KB of wasm each; docs/architecture.md, "Size budget"). Here a slice is sorted
//! through a permutation of indices that one `[usize]` sort with a `dyn` comparator
//! computes, so the page's module carries that sort once. Stable, as `sort_by` is.

use std::cmp::Ordering;

/// Sorts `v` stably by `cmp`, as `v.sort_by(cmp)` does.
pub fn sort_by<T>(v: &mut [T], cmp: impl Fn(&T, &T) -> Ordering) {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    sort_indices(&mut idx, &|a, b| cmp(&v[a], &v[b]));
    apply(v, &idx);
}

/// Sorts `v` stably by a key, as `v.sort_by_key(key)` does.
pub fn sort_by_key<T, K: Ord>(v: &mut [T], key: impl Fn(&T) -> K) {
    sort_by(v, |a, b| key(a).cmp(&key(b)));
}

#[inline(never)]
fn sort_indices(idx: &mut [usize], cmp: &dyn Fn(usize, usize) -> Ordering) {
    idx.sort_by(|&a, &b| cmp(a, b));
}

/// Puts the element at old position `idx[i]` at position i, in place: the element
/// wanted at i has moved on if its old place is before i; following the chain of
/// earlier swaps finds where it is now.
fn apply<T>(v: &mut [T], idx: &[usize]) {
    for i in 0..v.len() {
        let mut j = idx[i];
        while j < i {
            j = idx[j];
        }
        v.swap(i, j);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sorts_stably_as_the_standard_sort_does() {
        // Against the standard library's stable sort on pseudo-random keys with many
        // ties (so stability shows), for every length up to 64 and a few long ones.
        let mut seed: u64 = 0x2545_F491_4F6C_DD1D;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for n in (0..=64).chain([257, 1000, 4096]) {
            let v: Vec<(u64, usize)> = (0..n).map(|i| (next() % 7, i)).collect();
            let (mut a, mut b) = (v.clone(), v.clone());
            a.sort_by(|x, y| x.0.cmp(&y.0));
            sort_by(&mut b, |x, y| x.0.cmp(&y.0));
            assert_eq!(a, b, "n = {n}");
            let mut c = v.clone();
            sort_by_key(&mut c, |x| std::cmp::Reverse(x.0));
            let mut d = v;
            d.sort_by_key(|x| std::cmp::Reverse(x.0));
            assert_eq!(c, d, "n = {n}");
        }
    }
}
