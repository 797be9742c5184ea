//! A bounded pool of worker threads for training runs: at most `size` runs train at once, the
//! rest wait their turn. Training never runs on the async runtime's threads.

use std::collections::VecDeque;
use std::sync::{Arc, Condvar, Mutex};

type Job = Box<dyn FnOnce() + Send>;

#[derive(Clone)]
pub struct WorkerPool {
    queue: Arc<(Mutex<VecDeque<Job>>, Condvar)>,
    size: usize,
}

impl WorkerPool {
    pub fn new(size: usize) -> Self {
        let pool = WorkerPool {
            queue: Arc::new((Mutex::new(VecDeque::new()), Condvar::new())),
            size: size.max(1),
        };
        for index in 0..pool.size {
            let queue = pool.queue.clone();
            std::thread::Builder::new()
                .name(format!("policylab-worker-{index}"))
                .spawn(move || work(&queue))
                .expect("the operating system starts a worker thread");
        }
        pool
    }

    pub fn size(&self) -> usize {
        self.size
    }

    pub fn submit(&self, job: impl FnOnce() + Send + 'static) {
        let (jobs, ready) = &*self.queue;
        jobs.lock()
            .expect("the job queue is never poisoned")
            .push_back(Box::new(job));
        ready.notify_one();
    }
}

fn work(queue: &(Mutex<VecDeque<Job>>, Condvar)) {
    let (jobs, ready) = queue;
    loop {
        let job = {
            let mut waiting = jobs.lock().expect("the job queue is never poisoned");
            loop {
                if let Some(job) = waiting.pop_front() {
                    break job;
                }
                waiting = ready
                    .wait(waiting)
                    .expect("the job queue is never poisoned");
            }
        };
        // A panicking job must not take the worker down with it.
        let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(job));
    }
}
