//! One run's fan-out to its viewers. Metrics are numbered and kept; the latest of each view is
//! kept for viewers who join later; every other event (frames, state) is broadcast once. A viewer that falls behind loses frames, never metrics: it
//! is sent every metric exactly once and in order, from the history where the broadcast
//! dropped them.

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, RwLock};
use tokio::sync::broadcast;
use tokio::sync::broadcast::error::RecvError;

#[derive(Debug, Clone)]
enum HubEvent {
    /// The metric at this position of the history.
    Metric(usize),
    Other(Arc<str>),
}

pub struct Hub {
    sender: broadcast::Sender<HubEvent>,
    history: RwLock<Vec<Arc<str>>>,
    latest_views: Mutex<BTreeMap<String, Arc<str>>>,
}

impl Hub {
    /// A hub whose viewers may fall `capacity` events behind before they catch up from the
    /// history.
    pub fn new(capacity: usize) -> Arc<Hub> {
        Arc::new(Hub {
            sender: broadcast::channel(capacity).0,
            history: RwLock::new(Vec::new()),
            latest_views: Mutex::new(BTreeMap::new()),
        })
    }

    /// Keeps a metrics event and tells the viewers; the history's order is the send order.
    pub fn publish_metric(&self, text: String) {
        let mut history = self.history.write().unwrap();
        history.push(text.into());
        // No viewer is no error: the history keeps the metric.
        let _ = self.sender.send(HubEvent::Metric(history.len() - 1));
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

    pub fn metrics(&self) -> Vec<Arc<str>> {
        self.history.read().unwrap().clone()
    }

    pub fn metric_count(&self) -> usize {
        self.history.read().unwrap().len()
    }

    pub fn last_metric(&self) -> Option<Arc<str>> {
        self.history.read().unwrap().last().cloned()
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
        let missed = history.get(self.next_metric..).unwrap_or_default().to_vec();
        self.next_metric = history.len();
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
}
