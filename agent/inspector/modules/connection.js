// The WebSocket at /events: connecting, reconnecting with backoff while the header counts down,
// and sending commands.

import { REQUEST_QUERY } from './token.js';
import { state } from './state.js';
import { $ } from './dom.js';
import { short } from './format.js';
import { note, reportError } from './log.js';
import { loadGraph } from './graph-loading.js';
import { onEvent } from './events.js';
import { applyRunClasses, updateNowRunning } from './running.js';

let socket = null;
let backoff = 500;
let reconnectTimer = null;
let countdownTimer = null;
let everConnected = false;

function setConnection(value, detail) {
  $('status').dataset.connection = value;
  $('conn').textContent = value;
  $('conn-detail').textContent = detail || '';
}

export function connect() {
  clearTimeout(reconnectTimer);
  clearInterval(countdownTimer);
  setConnection('connecting');
  const url = new URL('events' + REQUEST_QUERY, location.href);
  url.protocol = location.protocol === 'https:' ? 'wss:' : 'ws:';
  let ws;
  try {
    ws = new WebSocket(url.href);
  } catch (err) {
    reportError('WebSocket', err);
    scheduleReconnect();
    return;
  }
  socket = ws;
  let opened = false;
  ws.addEventListener('open', () => {
    if (socket !== ws) return;
    opened = true;
    backoff = 500;
    setConnection('connected');
    // The bot may have restarted with other skills while this page was away.
    if (everConnected) {
      note('info', 'reconnected');
      loadGraph();
    }
    everConnected = true;
  });
  ws.addEventListener('message', (message) => {
    if (socket !== ws) return;
    let event;
    try {
      event = JSON.parse(message.data);
    } catch (err) {
      note('error', 'a message that is not JSON: ' + short(message.data, 80));
      return;
    }
    if (!event || typeof event !== 'object' || typeof event.type !== 'string') {
      note('error', 'a message without a type: ' + short(message.data, 80));
      return;
    }
    try {
      onEvent(event);
    } catch (err) {
      reportError('handling ' + event.type, err);
    }
  });
  ws.addEventListener('close', () => {
    if (socket !== ws) return;
    socket = null;
    if (opened) note('warn', 'the connection to the bot closed');
    // Runs are over as far as this page can tell; the next hello brings the truth.
    state.running.clear();
    state.runningSince.clear();
    applyRunClasses();
    updateNowRunning();
    scheduleReconnect();
  });
}

function scheduleReconnect() {
  const delay = Math.round(backoff * (0.8 + Math.random() * 0.4));
  backoff = Math.min(backoff * 2, 15000);
  const at = Date.now() + delay;
  const tick = () => {
    const left = Math.max(0, Math.ceil((at - Date.now()) / 1000));
    setConnection('disconnected', 'retrying in ' + left + ' s');
  };
  tick();
  clearInterval(countdownTimer);
  countdownTimer = setInterval(tick, 500);
  reconnectTimer = setTimeout(() => {
    clearInterval(countdownTimer);
    connect();
  }, delay);
}

export function send(command) {
  if (!socket || socket.readyState !== WebSocket.OPEN) {
    note('error', 'not connected: ' + command.command + ' was not sent');
    return false;
  }
  socket.send(JSON.stringify(command));
  note('info', 'sent ' + command.command + (command.skill ? ' ' + command.skill : '') + (command.args && command.args.length ? ' ' + short(command.args, 60) : ''));
  return true;
}
