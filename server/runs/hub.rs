//! One run's fan-out to its viewers. Metrics are numbered and kept; the latest of each view is
//! kept for viewers who join later; every other event (frames, state) is broadcast once. A
//! viewer that falls behind loses frames, never metrics: it is sent every metric exactly once
//! and in order, from the history where the broadcast dropped them.
//!
//! The history is bounded: past `KEPT_AT_MOST` metrics, every other one older than the newest
//! `KEPT_WHOLE` is dropped, again each time it fills. A viewer that joins late sees the whole
//! curve, coarser the older it is; a viewer less than `KEPT_WHOLE` metrics behind still gets
//! every metric. The recording keeps them all.

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, RwLock};
use tokio::sync::broadcast;
use tokio::sync::broadcast::error::RecvError;

/// The most metrics a run's history holds.
const KEPT_AT_MOST: usize = 4096;
/// The newest metrics thinning never touches.
const KEPT_WHOLE: usize = 2048;

#[derive(Debug, Clone)]
enum HubEvent {
    /// The metric of this number (from 0, in publishing order).
    Metric(usize),
    Other(Arc<str>),
}

/// The metrics kept, each with its number, in order; numbers are missing where it was thinned.
#[derive(Default)]
struct History {
    kept: Vec<(usize, Arc<str>)>,
    published: usize,
}

impl History {
    fn push(&mut self, text: Arc<str>) -> usize {
        let number = self.published;
        self.kept.push((number, text));
        self.published += 1;
        if self.kept.len() > KEPT_AT_MOST {
            self.thin();
        }
        number
    }

    /// Every other metric of those older than the newest `KEPT_WHOLE`, the first one kept.
    fn thin(&mut self) {
        let older = self.kept.len() - KEPT_WHOLE;
        let mut position = 0;
        self.kept.retain(|_| {
            position += 1;
            position > older || position % 2 == 1
        });
    }

    /// The kept metrics numbered `from` on.
    fn since(&self, from: usize) -> Vec<Arc<str>> {
        let start = self.kept.partition_point(|(n, _)| *n < from);
        self.kept[start..].iter().map(|(_, t)| t.clone()).collect()
    }
}

pub struct Hub {
    sender: broadcast::Sender<HubEvent>,
    history: RwLock<History>,
    latest_views: Mutex<BTreeMap<String, Arc<str>>>,
}

impl Hub {
    /// A hub whose viewers may fall `capacity` events behind before they catch up from the
    /// history.
    pub fn new(capacity: usize) -> Arc<Hub> {
        Arc::new(Hub {
            sender: broadcast::channel(capacity).0,
            history: RwLock::new(History::default()),
            latest_views: Mutex::new(BTreeMap::new()),
        })
    }

    /// Keeps a metrics event and tells the viewers; the history's order is the send order.
    pub fn publish_metric(&self, text: String) {
        let mut history = self.history.write().unwrap();
        let number = history.push(text.into());
        // No viewer is no error: the history keeps the metric.
        let _ = self.sender.send(HubEvent::Metric(number));
    }

    /// A view event, also kept as the view's latest state.
    pub fn publish_view(&self, name: &str, text: String) {
        let text: Arc<str> = text.into();
        self.latest_views
            .lock()
            .unwrap()
            .insert(name.to_string(), text.clone());
        let _ = self.sender.send(HubEvent::Other(text));
    }

    pub fn publish(&self, text: String) {
        let _ = self.sender.send(HubEvent::Other(text.into()));
    }

    /// The metrics kept (every one, unless the run is long enough to be thinned).
    pub fn metrics(&self) -> Vec<Arc<str>> {
        self.history.read().unwrap().since(0)
    }

    /// How many metrics were published, kept or not.
    pub fn metric_count(&self) -> usize {
        self.history.read().unwrap().published
    }

    pub fn last_metric(&self) -> Option<Arc<str>> {
        let history = self.history.read().unwrap();
        history.kept.last().map(|(_, t)| t.clone())
    }

    pub fn viewer_count(&self) -> usize {
        self.sender.receiver_count()
    }

    /// A new viewer, which will first be sent every metric so far.
    pub fn subscribe(self: &Arc<Self>) -> Viewer {
        Viewer {
            receiver: self.sender.subscribe(),
            hub: self.clone(),
            next_metric: 0,
        }
    }
}

pub struct Viewer {
    receiver: broadcast::Receiver<HubEvent>,
    hub: Arc<Hub>,
    /// The first metric this viewer has not been sent.
    next_metric: usize,
}

impl Viewer {
    /// What a new viewer is sent first: every metric so far, then the latest of each view.
    pub fn opening(&mut self) -> Vec<Arc<str>> {
        let mut opening = self.catch_up();
        opening.extend(self.hub.latest_views.lock().unwrap().values().cloned());
        opening
    }

    /// The metrics this viewer has not been sent yet, up to the newest.
    pub fn catch_up(&mut self) -> Vec<Arc<str>> {
        let history = self.hub.history.read().unwrap();
        let missed = history.since(self.next_metric);
        self.next_metric = history.published;
        missed
    }

    /// The next events to send, in order; None when the run's hub is gone.
    pub async fn next(&mut self) -> Option<Vec<Arc<str>>> {
        loop {
            match self.receiver.recv().await {
                Ok(HubEvent::Other(text)) => return Some(vec![text]),
                // Already sent from the history.
                Ok(HubEvent::Metric(index)) if index < self.next_metric => continue,
                Ok(HubEvent::Metric(_)) | Err(RecvError::Lagged(_)) => {
                    return Some(self.catch_up());
                }
                Err(RecvError::Closed) => return None,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn metric_numbers(batch: &[Arc<str>]) -> Vec<u64> {
        batch
            .iter()
            .filter_map(|t| t.strip_prefix("metric "))
            .map(|n| n.parse().unwrap())
            .collect()
    }

    #[tokio::test]
    async fn a_lagging_viewer_gets_every_metric_once_and_in_order() {
        let hub = Hub::new(4);
        let mut early = hub.subscribe();
        hub.publish_metric("metric 1".into());
        let mut late = hub.subscribe();
        let mut received = metric_numbers(&late.catch_up());
        for n in 2..=200u64 {
            hub.publish_metric(format!("metric {n}"));
            // Frames between metrics make the small buffer overflow many times over.
            for _ in 0..3 {
                hub.publish("frame".into());
            }
            // The viewer reads only every seventh round, so it lags again and again.
            if n % 7 == 0 {
                let batch = late.next().await.unwrap();
                received.extend(metric_numbers(&batch));
            }
        }
        hub.publish("end".into());
        loop {
            let batch = late.next().await.unwrap();
            received.extend(metric_numbers(&batch));
            if batch.iter().any(|t| &**t == "end") {
                break;
            }
        }
        assert_eq!(received, (1..=200).collect::<Vec<_>>());
        // A viewer that never read at all catches up the same way.
        let mut all = Vec::new();
        while all.len() < 200 {
            all.extend(metric_numbers(&early.next().await.unwrap()));
        }
        assert_eq!(all, (1..=200).collect::<Vec<_>>());
    }

    /// Ten thousand metrics: the history stays bounded and still spans the whole run, coarser
    /// the older; a viewer that kept up throughout got every one; a late one gets the kept
    /// ones, in order.
    #[tokio::test]
    async fn a_long_run_keeps_a_bounded_thinned_history_and_a_live_viewer_misses_nothing() {
        let hub = Hub::new(64);
        let mut live = hub.subscribe();
        let mut received = Vec::new();
        for n in 1..=10_000u64 {
            hub.publish_metric(format!("metric {n}"));
            if n % 32 == 0 {
                received.extend(metric_numbers(&live.next().await.unwrap()));
            }
        }
        while received.len() < 10_000 {
            received.extend(metric_numbers(&live.next().await.unwrap()));
        }
        assert_eq!(received, (1..=10_000).collect::<Vec<_>>());
        assert_eq!(hub.metric_count(), 10_000);
        let kept = metric_numbers(&hub.subscribe().catch_up());
        assert!(kept.len() <= KEPT_AT_MOST, "{} kept", kept.len());
        assert_eq!(kept[0], 1, "the start of the curve is kept");
        assert!(kept.windows(2).all(|w| w[0] < w[1]));
        let newest: Vec<u64> = (10_000 - KEPT_WHOLE as u64 + 1..=10_000).collect();
        assert_eq!(
            kept[kept.len() - KEPT_WHOLE..],
            newest[..],
            "the newest are whole"
        );
        // Older metrics are spaced wider than newer ones.
        let gap = |i: usize| kept[i + 1] - kept[i];
        assert!(gap(0) > gap(kept.len() - KEPT_WHOLE - 2), "{kept:?}");
    }
}
