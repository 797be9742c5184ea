//! A bounded pool of worker threads for training runs: at most `size` runs train at once, the
//! rest wait their turn. Turns go round the sessions with runs waiting, one run each, so one
//! session's comparison of 32 runs does not hold everybody else's single run back. Training
//! never runs on the async runtime's threads.

use std::collections::{BTreeMap, VecDeque};
use std::sync::{Arc, Condvar, Mutex};

type Job = Box<dyn FnOnce() + Send>;

/// The runs waiting, by session, and the order in which the sessions get their next turn.
#[derive(Default)]
struct Queue {
    waiting: BTreeMap<String, VecDeque<(u64, Job)>>,
    turns: VecDeque<String>,
    next_ticket: u64,
}

impl Queue {
    fn push(&mut self, owner: &str, job: Job) -> u64 {
        let ticket = self.next_ticket;
        self.next_ticket += 1;
        let queue = self.waiting.entry(owner.to_string()).or_default();
        if queue.is_empty() {
            self.turns.push_back(owner.to_string());
        }
        queue.push_back((ticket, job));
        ticket
    }

    /// The job whose turn it is: the first of the session whose turn it is.
    fn pop(&mut self) -> Option<Job> {
        let owner = self.turns.pop_front()?;
        let queue = self.waiting.get_mut(&owner)?;
        let (_, job) = queue.pop_front()?;
        if queue.is_empty() {
            self.waiting.remove(&owner);
        } else {
            self.turns.push_back(owner);
        }
        Some(job)
    }

    /// How many jobs go before `ticket`, taking the turns as they stand.
    fn ahead_of(&self, ticket: u64) -> Option<usize> {
        let mut remaining: BTreeMap<&str, VecDeque<u64>> = self
            .waiting
            .iter()
            .map(|(owner, jobs)| (owner.as_str(), jobs.iter().map(|(t, _)| *t).collect()))
            .collect();
        let mut turns: VecDeque<&str> = self.turns.iter().map(String::as_str).collect();
        let mut ahead = 0;
        while let Some(owner) = turns.pop_front() {
            let tickets = remaining.get_mut(owner)?;
            if tickets.pop_front()? == ticket {
                return Some(ahead);
            }
            ahead += 1;
            if !tickets.is_empty() {
                turns.push_back(owner);
            }
        }
        None
    }
}

#[derive(Clone)]
pub struct WorkerPool {
    queue: Arc<(Mutex<Queue>, Condvar)>,
    size: usize,
}

impl WorkerPool {
    pub fn new(size: usize) -> Self {
        let pool = WorkerPool {
            queue: Arc::new((Mutex::new(Queue::default()), Condvar::new())),
            size: size.max(1),
        };
        for index in 0..pool.size {
            let queue = pool.queue.clone();
            std::thread::Builder::new()
                .name(format!("policylab-worker-{index}"))
                .spawn(move || {
                    yield_to_the_pages();
                    work(&queue)
                })
                .expect("the operating system starts a worker thread");
        }
        pool
    }

    /// Queues `job` for the session `owner`; its ticket, for `ahead_of`.
    pub fn submit(&self, owner: &str, job: impl FnOnce() + Send + 'static) -> u64 {
        let (queue, ready) = &*self.queue;
        let ticket = queue
            .lock()
            .expect("the job queue is never poisoned")
            .push(owner, Box::new(job));
        ready.notify_one();
        ticket
    }

    /// How many queued jobs start before the one with `ticket` (None once it has started).
    pub fn ahead_of(&self, ticket: u64) -> Option<usize> {
        let (queue, _) = &*self.queue;
        queue
            .lock()
            .expect("the job queue is never poisoned")
            .ahead_of(ticket)
    }
}

/// Lowers the calling thread's priority to the least (Linux nice 19, a thread's own): training and
/// animation take what the server's threads leave, so pages and sockets answer at once however
/// many runs train.
pub fn yield_to_the_pages() {
    set_niceness(19);
}

/// Lets glibc give each thread a heap of its own (up to 1024, not 8 per core). With shared
/// heaps a training thread, preempted while it holds its heap's lock, stalls a server thread
/// that allocates from the same heap, for as long as the training thread waits for a
/// processor: page loads under load took 120-180 ms at the 99th percentile, 21 ms with a heap
/// each. Called before the server starts its threads.
pub fn a_heap_per_thread() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // Safe: mallopt only sets an allocator parameter.
    unsafe {
        libc::mallopt(libc::M_ARENA_MAX, 1024);
    }
}

/// The calling thread's priority (Linux nice, a thread's own; 0 normal, 19 the least).
pub fn set_niceness(nice: i32) {
    // Safe: setpriority only reads its arguments; on Linux, who = 0 is the calling thread.
    #[cfg(target_os = "linux")]
    unsafe {
        libc::setpriority(libc::PRIO_PROCESS, 0, nice);
    }
}

fn work(queue: &(Mutex<Queue>, Condvar)) {
    let (jobs, ready) = queue;
    loop {
        let job = {
            let mut waiting = jobs.lock().expect("the job queue is never poisoned");
            loop {
                if let Some(job) = waiting.pop() {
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Session a queues three jobs, then b one: b's goes second, not fourth, and each job's
    /// place is the order they are taken in.
    #[test]
    fn turns_go_round_the_sessions_and_places_are_the_order_jobs_are_taken() {
        let mut queue = Queue::default();
        let taken = Arc::new(Mutex::new(Vec::new()));
        let job = |name: &'static str| -> Job {
            let taken = taken.clone();
            Box::new(move || taken.lock().unwrap().push(name))
        };
        let tickets = [
            queue.push("a", job("a1")),
            queue.push("a", job("a2")),
            queue.push("a", job("a3")),
            queue.push("b", job("b1")),
        ];
        let places: Vec<Option<usize>> = tickets.iter().map(|&t| queue.ahead_of(t)).collect();
        assert_eq!(places, [Some(0), Some(2), Some(3), Some(1)]);
        while let Some(job) = queue.pop() {
            job();
        }
        assert_eq!(*taken.lock().unwrap(), ["a1", "b1", "a2", "a3"]);
        assert_eq!(queue.ahead_of(tickets[0]), None, "a job taken has no place");
    }
}
