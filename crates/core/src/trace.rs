//! A fixed-capacity ring buffer of the outer end's path, allocated once, never per frame.

use glam::DVec2;

/// One recorded position of the outer end b′, with its simulated time. `repr(C)` so the
/// bindings can hand the buffer to JavaScript as a `Float64Array` of `[x, y, t]` triples.
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub struct TracePoint {
    /// x of b′ from O, m.
    pub x_m: f64,
    /// y of b′ from O, m (up).
    pub y_m: f64,
    /// Simulated time, s.
    pub t_secs: f64,
}

/// The last `capacity` trace points; the oldest is overwritten first.
#[derive(Clone, Debug)]
pub struct TraceRing {
    points: Vec<TracePoint>,
    /// Index the next point is written to.
    head: usize,
    len: usize,
    /// Times the ring was cleared, so a copy elsewhere (the GPU's) knows to start over.
    clears: u64,
    /// Points pushed since the last clear: push `k` went to index `k mod capacity`.
    pushed_since_clear: u64,
}

impl TraceRing {
    /// An empty ring holding up to `capacity` points (at least one).
    pub fn new(capacity: usize) -> Self {
        Self {
            points: vec![TracePoint::default(); capacity.max(1)],
            head: 0,
            len: 0,
            clears: 0,
            pushed_since_clear: 0,
        }
    }

    /// Appends a point, dropping the oldest when full.
    #[inline]
    pub fn push(&mut self, position: DVec2, t_secs: f64) {
        self.points[self.head] = TracePoint {
            x_m: position.x,
            y_m: position.y,
            t_secs,
        };
        self.head = (self.head + 1) % self.points.len();
        self.len = (self.len + 1).min(self.points.len());
        self.pushed_since_clear += 1;
    }

    /// Forgets every point (no deallocation).
    pub fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
        self.clears += 1;
        self.pushed_since_clear = 0;
    }

    /// `(clears so far, points pushed since the last clear)`: what a mirror of the ring needs
    /// to copy only the points it has not seen.
    pub fn revision(&self) -> (u64, u64) {
        (self.clears, self.pushed_since_clear)
    }

    /// Points held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no point is held.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Points it can hold.
    pub fn capacity(&self) -> usize {
        self.points.len()
    }

    /// The points oldest first, as up to two contiguous slices.
    pub fn as_slices(&self) -> (&[TracePoint], &[TracePoint]) {
        let capacity = self.points.len();
        let start = (self.head + capacity - self.len) % capacity;
        if start + self.len <= capacity {
            (&self.points[start..start + self.len], &[])
        } else {
            (&self.points[start..], &self.points[..self.head])
        }
    }

    /// The points oldest first.
    pub fn iter(&self) -> impl DoubleEndedIterator<Item = &TracePoint> {
        let (older, newer) = self.as_slices();
        older.iter().chain(newer)
    }

    /// The newest point, if any.
    pub fn latest(&self) -> Option<&TracePoint> {
        self.iter().next_back()
    }

    /// The raw storage (`capacity` points, valid or stale) and the index of the oldest valid
    /// one: what a zero-copy view hands to the renderer.
    pub fn raw(&self) -> (&[TracePoint], usize) {
        let capacity = self.points.len();
        (&self.points, (self.head + capacity - self.len) % capacity)
    }
}
