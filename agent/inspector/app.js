// The odyssey live-inspection page: the skill graph, the running plan, the inventory and the
// event log of one bot, fed by the WebSocket at /events (docs/inspect-protocol.md).
// Plain browser JavaScript, no libraries: the page is shipped inside the binary.
'use strict';

(function () {
  const SVG_NS = 'http://www.w3.org/2000/svg';
  const TOKEN = new URLSearchParams(location.search).get('token');
  const TOKEN_QUERY = TOKEN ? '?token=' + encodeURIComponent(TOKEN) : '';
  const LOG_MAX = 500;
  const RECENT_MS = 30000; // how long a node shows that it finished or failed
  const GRAPH_RETRY_MS = 3000;

  // ---------------------------------------------------------------- small helpers

  const $ = (id) => document.getElementById(id);

  function h(tag, props, ...children) {
    const node = document.createElement(tag);
    if (props) {
      for (const [key, value] of Object.entries(props)) {
        if (value == null || value === false) continue;
        if (key === 'class') node.className = value;
        else if (key === 'text') node.textContent = value;
        else if (key === 'dataset') Object.assign(node.dataset, value);
        else if (key.startsWith('on') && typeof value === 'function') node.addEventListener(key.slice(2), value);
        else node.setAttribute(key, value === true ? '' : String(value));
      }
    }
    for (const child of children.flat()) {
      if (child == null || child === false) continue;
      node.append(child instanceof Node ? child : String(child));
    }
    return node;
  }

  function svgEl(tag, attrs) {
    const node = document.createElementNS(SVG_NS, tag);
    if (attrs) for (const [key, value] of Object.entries(attrs)) node.setAttribute(key, String(value));
    return node;
  }

  // Errors inside the page's own handlers: reported on the console with a prefix the browser
  // check looks for, and as a note in the log, without stopping the event stream.
  function reportError(where, err) {
    console.error('[inspector] ' + where + ':', err);
    note('error', where + ': ' + (err && err.message ? err.message : String(err)));
  }

  function short(value, max = 90) {
    let text;
    if (value === undefined) return '';
    if (typeof value === 'string') text = value;
    else {
      try { text = JSON.stringify(value); } catch (_) { text = String(value); }
    }
    if (text === undefined) return '';
    text = text.replace(/\s+/g, ' ').trim();
    return text.length > max ? text.slice(0, max - 1) + '…' : text;
  }

  function fmtSeconds(seconds) {
    if (typeof seconds !== 'number' || !isFinite(seconds)) return '';
    if (seconds < 1) return Math.round(seconds * 1000) + ' ms';
    if (seconds < 60) return seconds.toFixed(1) + ' s';
    const minutes = Math.floor(seconds / 60);
    return minutes + ' m ' + Math.round(seconds - minutes * 60) + ' s';
  }

  function fmtTime(ms) {
    const date = new Date(typeof ms === 'number' ? ms : Date.now());
    const pad = (n, w = 2) => String(n).padStart(w, '0');
    return pad(date.getHours()) + ':' + pad(date.getMinutes()) + ':' + pad(date.getSeconds()) + '.' + pad(date.getMilliseconds(), 3);
  }

  // An item pattern is one name or a list of alternatives.
  function fmtItem(item) {
    if (Array.isArray(item)) return item.join(' | ');
    return item == null ? '?' : String(item);
  }

  function plural(n, one, many) {
    return n + ' ' + (n === 1 ? one : many || one + 's');
  }

  const CATEGORY_COLORS = {
    primitive: '#9aa8ba',
    craft: '#e3b341',
    collect: '#4cc38a',
    kill: '#f47067',
    mine: '#5aa9ff',
    equip: '#39c5cf',
    smelt: '#f0883e',
    breed: '#f778ba',
    cook: '#c297ff',
    place: '#8e9dff',
    make: '#d4a373',
    plant: '#a6d94d',
    other: '#7d8794',
  };

  function categoryColor(category) {
    if (CATEGORY_COLORS[category]) return CATEGORY_COLORS[category];
    let hash = 0;
    for (const ch of String(category)) hash = (hash * 31 + ch.charCodeAt(0)) >>> 0;
    return 'hsl(' + (hash % 360) + ' 55% 64%)';
  }

  // ---------------------------------------------------------------- state

  const state = {
    model: null,          // the graph as loaded, with its layout
    nodes: new Map(),     // skill name -> <g class="node">
    selected: null,
    running: new Map(),   // skill name -> how many runs of it are in progress
    runningSince: new Map(),
    recent: new Map(),    // skill name -> { cls: 'finished' | 'failed', timer }
    zoom: 1,
    zoomTouched: false,
    hello: null,
    inventory: null,
    previousInventory: null,
    inventorySort: 'name',
    plan: null,           // { skill, steps: [{ skill, runs, done, el, state }] }
    events: 0,
    commands: null,
  };

  // ---------------------------------------------------------------- the graph model

  function buildModel(json) {
    const skills = Array.isArray(json && json.skills) ? json.skills.filter((s) => s && typeof s.name === 'string') : [];
    const byName = new Map();
    for (const skill of skills) if (!byName.has(skill.name)) byName.set(skill.name, skill);
    const out = new Map();
    const inc = new Map();
    for (const name of byName.keys()) {
      out.set(name, []);
      inc.set(name, []);
    }
    const edges = new Map();
    for (const edge of (json && Array.isArray(json.edges) ? json.edges : [])) {
      if (!edge || !byName.has(edge.from) || !byName.has(edge.to) || edge.from === edge.to) continue;
      const key = edge.from + '\u0000' + edge.to;
      let merged = edges.get(key);
      if (!merged) {
        merged = { from: edge.from, to: edge.to, declared: false, called: false };
        edges.set(key, merged);
        out.get(edge.from).push(edge.to);
        inc.get(edge.to).push(edge.from);
      }
      merged.declared = merged.declared || !!edge.declared;
      merged.called = merged.called || !!edge.called;
    }
    // Layer: the longest path down to a leaf (a cycle, should there be one, is cut where found).
    const layer = new Map();
    const onPath = new Set();
    const visit = (name) => {
      if (layer.has(name)) return layer.get(name);
      if (onPath.has(name)) return 0;
      onPath.add(name);
      let depth = 0;
      for (const dep of out.get(name)) depth = Math.max(depth, visit(dep) + 1);
      onPath.delete(name);
      layer.set(name, depth);
      return depth;
    };
    for (const name of byName.keys()) visit(name);
    return { byName, out, inc, edges: [...edges.values()], layer };
  }

  // Every skill reachable from `name` along its edges, `name` itself left out.
  function closureOf(model, name) {
    const seen = new Set();
    const stack = [...(model.out.get(name) || [])];
    while (stack.length) {
      const next = stack.pop();
      if (seen.has(next)) continue;
      seen.add(next);
      for (const dep of model.out.get(next) || []) stack.push(dep);
    }
    seen.delete(name);
    return seen;
  }

  // ---------------------------------------------------------------- layout

  const NODE_H = 20;
  const ROW_H = 26;
  const COL_GAP = 92;
  const PAD_X = 28;
  const PAD_TOP = 44;
  const PAD_BOTTOM = 24;
  const TEXT_PAD = 10;
  const NODE_FONT_SIZE = 11.5;

  let measureCtx = null;
  function textWidth(text) {
    if (!measureCtx) {
      measureCtx = document.createElement('canvas').getContext('2d');
      const family = getComputedStyle(document.body).getPropertyValue('--node-font').trim() || 'sans-serif';
      measureCtx.font = '500 ' + NODE_FONT_SIZE + 'px ' + family;
    }
    return measureCtx.measureText(text).width;
  }

  function layout(model) {
    const maxLayer = Math.max(0, ...model.layer.values());
    const columns = Array.from({ length: maxLayer + 1 }, () => []);
    for (const [name, L] of model.layer) columns[L].push(name);
    const cat = (name) => model.byName.get(name).category || '';
    for (const column of columns) column.sort((a, b) => cat(a).localeCompare(cat(b)) || a.localeCompare(b));
    const maxRows = Math.max(1, ...columns.map((c) => c.length));
    const height = (maxRows - 1) * ROW_H;
    const y = new Map();
    const spread = (column) => {
      const offset = (height - (column.length - 1) * ROW_H) / 2;
      column.forEach((name, i) => y.set(name, offset + i * ROW_H));
    };
    columns.forEach(spread);
    const mean = (names) => names.reduce((sum, n) => sum + y.get(n), 0) / names.length;

    // Order each column by the barycentre of its neighbours, sweeping both ways.
    for (let sweep = 0; sweep < 12; sweep++) {
      const upward = sweep % 2 === 0;
      const order = columns.map((_, i) => i);
      if (!upward) order.reverse();
      for (const L of order) {
        const column = columns[L];
        const key = new Map();
        column.forEach((name, i) => {
          const neighbours = upward ? model.out.get(name) : model.inc.get(name);
          key.set(name, neighbours.length ? mean(neighbours) : y.get(name) + i * 1e-3);
        });
        column.sort((a, b) => key.get(a) - key.get(b) || a.localeCompare(b));
        spread(column);
      }
    }
    // Then let the sparser columns drift towards their neighbours, keeping their order.
    for (let pass = 0; pass < 6; pass++) {
      for (const column of columns) {
        if (column.length >= maxRows) continue;
        const want = column.map((name) => {
          const neighbours = model.out.get(name).concat(model.inc.get(name));
          return neighbours.length ? mean(neighbours) : y.get(name);
        });
        const pos = want.slice();
        for (let i = 0; i < pos.length; i++) {
          pos[i] = Math.max(pos[i], i === 0 ? 0 : pos[i - 1] + ROW_H);
        }
        for (let i = pos.length - 1; i >= 0; i--) {
          pos[i] = Math.min(pos[i], i === pos.length - 1 ? height : pos[i + 1] - ROW_H);
        }
        for (let i = 0; i < pos.length; i++) {
          pos[i] = Math.max(pos[i], i === 0 ? 0 : pos[i - 1] + ROW_H);
        }
        column.forEach((name, i) => y.set(name, Math.round(pos[i])));
      }
    }

    const colX = [];
    const colW = [];
    let x = PAD_X;
    for (const column of columns) {
      const widest = Math.max(60, ...column.map((name) => textWidth(name)));
      colX.push(x);
      colW.push(Math.ceil(widest + 2 * TEXT_PAD + 4));
      x += colW[colW.length - 1] + COL_GAP;
    }
    const positions = new Map();
    columns.forEach((column, L) => {
      for (const name of column) positions.set(name, { x: colX[L], y: PAD_TOP + y.get(name), w: colW[L], layer: L });
    });
    return {
      positions,
      columns,
      colX,
      colW,
      width: x - COL_GAP + PAD_X,
      height: PAD_TOP + height + NODE_H + PAD_BOTTOM,
    };
  }

  // ---------------------------------------------------------------- drawing the graph

  let svg = null;
  let edgeEls = [];

  function renderGraph() {
    const model = state.model;
    const container = $('graph');
    const view = model.view;
    state.nodes = new Map();
    edgeEls = [];

    svg = svgEl('svg', {
      class: 'graph-svg',
      viewBox: '0 0 ' + view.width + ' ' + view.height,
      role: 'img',
      'aria-label': 'skill dependency graph',
    });
    const defs = svgEl('defs');
    for (const [id, cls] of [['arrow', 'arrow'], ['arrow-hl', 'arrow hl'], ['arrow-hover', 'arrow hover']]) {
      const marker = svgEl('marker', {
        id, class: cls, viewBox: '0 0 8 8', refX: 7.5, refY: 4, markerWidth: 6, markerHeight: 6, orient: 'auto-start-reverse',
        markerUnits: 'userSpaceOnUse',
      });
      marker.append(svgEl('path', { d: 'M0,0.8 L8,4 L0,7.2 z' }));
      defs.append(marker);
    }
    svg.append(defs);

    // Column bands and their labels.
    const bands = svgEl('g', { class: 'bands' });
    view.columns.forEach((column, L) => {
      bands.append(svgEl('rect', {
        class: 'band', x: view.colX[L] - 10, y: 8, width: view.colW[L] + 20, height: view.height - 16, rx: 8,
      }));
      const label = svgEl('text', { class: 'band-label', x: view.colX[L] + view.colW[L] / 2, y: 27 });
      label.textContent = (L === 0 ? 'leaves' : 'layer ' + L) + ' · ' + column.length;
      bands.append(label);
    });
    svg.append(bands);

    const edgeLayer = svgEl('g', { class: 'edges' });
    for (const edge of model.edges) {
      const a = view.positions.get(edge.from);
      const b = view.positions.get(edge.to);
      const path = svgEl('path', { class: 'edge' + (edge.declared ? ' declared' : '') + (edge.called ? ' called' : ''), d: edgePath(a, b) });
      path.dataset.from = edge.from;
      path.dataset.to = edge.to;
      edgeLayer.append(path);
      edgeEls.push(path);
    }
    svg.append(edgeLayer);

    const nodeLayer = svgEl('g', { class: 'nodes' });
    for (const [name, pos] of view.positions) {
      const skill = model.byName.get(name);
      const color = categoryColor(skill.category);
      const g = svgEl('g', { class: 'node', transform: 'translate(' + pos.x + ',' + pos.y + ')' });
      g.dataset.skill = name;
      g.dataset.category = skill.category || '';
      g.style.setProperty('--c', color);
      const title = svgEl('title');
      title.textContent = name + ' (' + (skill.category || 'no category') + ')' + (skill.description ? '\n' + skill.description : '');
      g.append(title);
      g.append(svgEl('rect', { class: 'box', width: pos.w, height: NODE_H, rx: 5 }));
      g.append(svgEl('rect', { class: 'accent', x: 0, y: 0, width: 4, height: NODE_H, rx: 2 }));
      const text = svgEl('text', { x: TEXT_PAD, y: NODE_H / 2 + 0.5 });
      text.textContent = name;
      g.append(text);
      nodeLayer.append(g);
      state.nodes.set(name, g);
    }
    svg.append(nodeLayer);

    container.replaceChildren(svg);
    applyZoom();
    applySelection();
    applyRunClasses();
    applyFilter(false);
  }

  // From the side of the depending skill to the side of its dependency.
  function edgePath(a, b) {
    let x1, x2;
    const y1 = a.y + NODE_H / 2;
    const y2 = b.y + NODE_H / 2;
    if (a.x > b.x) {
      x1 = a.x;
      x2 = b.x + b.w;
    } else if (a.x < b.x) {
      x1 = a.x + a.w;
      x2 = b.x;
    } else {
      x1 = a.x;
      x2 = b.x;
      const bend = a.x - 40;
      return 'M' + x1 + ',' + y1 + ' C' + bend + ',' + y1 + ' ' + bend + ',' + y2 + ' ' + x2 + ',' + y2;
    }
    const dx = Math.max(30, Math.abs(x1 - x2) * 0.45) * Math.sign(x2 - x1);
    return 'M' + x1 + ',' + y1 + ' C' + (x1 + dx) + ',' + y1 + ' ' + (x2 - dx) + ',' + y2 + ' ' + x2 + ',' + y2;
  }

  function setModel(json) {
    const model = buildModel(json);
    model.view = layout(model);
    const firstTime = !state.model;
    state.model = model;
    if (state.selected && !model.byName.has(state.selected)) state.selected = null;
    $('skill-count').textContent = String(model.byName.size);
    renderLegend();
    renderGraph();
    renderSelected();
    if (firstTime && !state.zoomTouched) fitHeight();
    if (firstTime) {
      const wanted = decodeURIComponent((location.hash.match(/skill=([^&]+)/) || [])[1] || '');
      if (wanted && model.byName.has(wanted)) select(wanted, { scroll: true });
    }
  }

  function renderLegend() {
    const counts = new Map();
    for (const skill of state.model.byName.values()) counts.set(skill.category, (counts.get(skill.category) || 0) + 1);
    const entries = [...counts].sort((a, b) => b[1] - a[1] || String(a[0]).localeCompare(String(b[0])));
    $('legend').replaceChildren(
      ...entries.map(([category, n]) => h('span', { class: 'legend-item', title: plural(n, 'skill') },
        h('i', { style: '--c:' + categoryColor(category) }), category || 'none', h('b', { text: String(n) }))),
      h('span', { class: 'legend-item edge-key' }, h('i', { class: 'line declared' }), 'declared'),
      h('span', { class: 'legend-item edge-key' }, h('i', { class: 'line called' }), 'called only'),
      h('span', { class: 'legend-item edge-key' }, h('i', { class: 'ring running' }), 'running'),
      h('span', { class: 'legend-item edge-key' }, h('i', { class: 'ring finished' }), 'finished'),
      h('span', { class: 'legend-item edge-key' }, h('i', { class: 'ring failed' }), 'failed'),
    );
  }

  // ---------------------------------------------------------------- zoom and pan

  function applyZoom() {
    if (!svg || !state.model) return;
    const view = state.model.view;
    svg.setAttribute('width', String(Math.round(view.width * state.zoom)));
    svg.setAttribute('height', String(Math.round(view.height * state.zoom)));
    $('zoom-level').textContent = Math.round(state.zoom * 100) + '%';
  }

  function setZoom(zoom, anchorX, anchorY) {
    const container = $('graph');
    const clamped = Math.min(2.5, Math.max(0.15, zoom));
    if (anchorX === undefined) {
      anchorX = container.clientWidth / 2;
      anchorY = container.clientHeight / 2;
    }
    const px = (container.scrollLeft + anchorX) / state.zoom;
    const py = (container.scrollTop + anchorY) / state.zoom;
    state.zoom = clamped;
    applyZoom();
    container.scrollLeft = px * clamped - anchorX;
    container.scrollTop = py * clamped - anchorY;
  }

  function fitAll() {
    if (!state.model) return;
    const container = $('graph');
    const view = state.model.view;
    state.zoom = Math.min(2.5, Math.max(0.15, Math.min(container.clientWidth / view.width, container.clientHeight / view.height)));
    applyZoom();
    container.scrollLeft = 0;
    container.scrollTop = 0;
  }

  // The first view: the whole height of the graph, but never so small the names are unreadable.
  function fitHeight() {
    const container = $('graph');
    const view = state.model.view;
    state.zoom = Math.min(1, Math.max(0.8, (container.clientHeight - 4) / view.height));
    applyZoom();
    container.scrollLeft = 0;
    container.scrollTop = Math.max(0, (container.scrollHeight - container.clientHeight) / 2);
  }

  function scrollToNode(name, smooth = true) {
    const pos = state.model && state.model.view.positions.get(name);
    if (!pos) return;
    const container = $('graph');
    const cx = (pos.x + pos.w / 2) * state.zoom;
    const cy = (pos.y + NODE_H / 2) * state.zoom;
    container.scrollTo({
      left: cx - container.clientWidth / 2,
      top: cy - container.clientHeight / 2,
      behavior: smooth ? 'smooth' : 'auto',
    });
  }

  function setupPanZoom() {
    const container = $('graph');
    container.addEventListener('wheel', (event) => {
      if (!state.model || event.shiftKey) return; // shift+wheel scrolls sideways
      event.preventDefault();
      const rect = container.getBoundingClientRect();
      const factor = Math.exp(-event.deltaY * (event.deltaMode === 1 ? 0.05 : 0.0015));
      state.zoomTouched = true;
      setZoom(state.zoom * factor, event.clientX - rect.left, event.clientY - rect.top);
    }, { passive: false });

    let drag = null;
    container.addEventListener('pointerdown', (event) => {
      if (event.button !== 0) return;
      drag = { x: event.clientX, y: event.clientY, left: container.scrollLeft, top: container.scrollTop, moved: false, id: event.pointerId };
    });
    container.addEventListener('pointermove', (event) => {
      if (!drag || drag.id !== event.pointerId) return;
      const dx = event.clientX - drag.x;
      const dy = event.clientY - drag.y;
      if (!drag.moved && Math.hypot(dx, dy) > 4) {
        drag.moved = true;
        container.classList.add('panning');
        try { container.setPointerCapture(event.pointerId); } catch (_) { /* released already */ }
      }
      if (drag.moved) {
        container.scrollLeft = drag.left - dx;
        container.scrollTop = drag.top - dy;
      }
    });
    const end = (event) => {
      if (!drag || drag.id !== event.pointerId) return;
      if (drag.moved) {
        container.classList.remove('panning');
        const suppress = (e) => { e.stopPropagation(); e.preventDefault(); };
        container.addEventListener('click', suppress, { capture: true, once: true });
        setTimeout(() => container.removeEventListener('click', suppress, { capture: true }), 0);
      }
      drag = null;
    };
    container.addEventListener('pointerup', end);
    container.addEventListener('pointercancel', end);

    container.addEventListener('click', (event) => {
      const node = event.target.closest && event.target.closest('g.node');
      if (node) select(node.dataset.skill);
      else if (event.target.closest && event.target.closest('svg')) select(null);
    });

    let hovered = null;
    container.addEventListener('mouseover', (event) => {
      const node = event.target.closest && event.target.closest('g.node');
      const name = node ? node.dataset.skill : null;
      if (name === hovered) return;
      hovered = name;
      for (const edge of edgeEls) {
        edge.classList.toggle('hover', !!name && (edge.dataset.from === name || edge.dataset.to === name));
      }
    });

    $('zoom-in').addEventListener('click', () => { state.zoomTouched = true; setZoom(state.zoom * 1.25); });
    $('zoom-out').addEventListener('click', () => { state.zoomTouched = true; setZoom(state.zoom / 1.25); });
    $('zoom-fit').addEventListener('click', () => { state.zoomTouched = true; fitAll(); });
  }

  // ---------------------------------------------------------------- selection

  function select(name, options = {}) {
    const model = state.model;
    state.selected = name && model && model.byName.has(name) ? name : null;
    applySelection();
    renderSelected();
    const hash = state.selected ? '#skill=' + encodeURIComponent(state.selected) : '';
    if (location.hash !== hash) history.replaceState(null, '', location.pathname + location.search + hash);
    if (state.selected && options.scroll) scrollToNode(state.selected, options.smooth !== false);
  }

  function applySelection() {
    if (!svg) return;
    const name = state.selected;
    const closure = name ? closureOf(state.model, name) : new Set();
    svg.classList.toggle('has-selection', !!name);
    for (const [skill, g] of state.nodes) {
      g.classList.toggle('selected', skill === name);
      g.classList.toggle('in-closure', closure.has(skill));
    }
    for (const edge of edgeEls) {
      const inside = !!name && (edge.dataset.from === name || closure.has(edge.dataset.from)) && closure.has(edge.dataset.to);
      edge.classList.toggle('hl', inside);
    }
    // Highlighted edges drawn last, over the dimmed ones.
    const layer = svg.querySelector('g.edges');
    if (layer) for (const edge of edgeEls) if (edge.classList.contains('hl')) layer.append(edge);
  }

  function chip(name, extra) {
    const skill = state.model && state.model.byName.get(name);
    return h('li', {
      class: 'chip' + (extra ? ' ' + extra : ''),
      dataset: { skill: name },
      style: '--c:' + categoryColor(skill ? skill.category : ''),
      title: skill ? skill.category : '',
      onclick: () => select(name, { scroll: true }),
    }, name);
  }

  function fmtRequirement(req) {
    const count = typeof req.count === 'number' ? req.count : 1;
    const parts = [h('b', { text: count + ' × ' + fmtItem(req.item) })];
    if (req.via) {
      parts.push(' via ');
      parts.push(state.model && state.model.byName.has(req.via)
        ? h('a', { href: '#skill=' + encodeURIComponent(req.via), onclick: (e) => { e.preventDefault(); select(req.via, { scroll: true }); } }, req.via)
        : h('span', { class: 'bad', text: req.via }));
    }
    if (req.keep) parts.push(h('span', { class: 'tag', text: 'kept', title: 'not used up' }));
    if (typeof req.per === 'number' && req.per !== 1) parts.push(h('span', { class: 'tag', text: 'per ' + req.per }));
    for (const [key, value] of Object.entries(req)) {
      if (!['item', 'count', 'via', 'keep', 'per'].includes(key) && value != null && value !== false) {
        parts.push(h('span', { class: 'tag', text: key + ' ' + short(value, 30) }));
      }
    }
    return h('li', null, parts);
  }

  function renderSelected() {
    const name = state.selected;
    const model = state.model;
    const skill = name && model ? model.byName.get(name) : null;
    $('selected-empty').hidden = !!skill;
    $('selected-details').hidden = !skill;
    $('run-selected').disabled = !skill;
    $('run-selected').title = skill ? 'Run ' + name + ' through the resolver' : 'Select a skill to run it';
    if (!skill) {
      $('selected-name').textContent = '';
      $('closure').replaceChildren();
      $('closure-count').textContent = '';
      return;
    }
    $('selected-name').textContent = name;
    const pos = model.view.positions.get(name);
    $('selected-meta').replaceChildren(...[
      h('span', { class: 'cat', style: '--c:' + categoryColor(skill.category) }, skill.category || 'no category'),
      h('span', { class: 'muted', text: pos && pos.layer === 0 ? 'leaf' : 'layer ' + (pos ? pos.layer : '?') }),
      skill.file ? h('span', { class: 'mono muted', text: skill.file + (skill.line ? ':' + skill.line : '') }) : null,
      skill.format ? h('span', { class: 'muted', text: skill.format }) : null,
      skill.batch ? h('span', { class: 'tag', text: 'batch', title: 'runs once for several' }) : null,
    ].filter(Boolean));
    $('selected-description').textContent = skill.description || 'No description.';
    $('selected-description').classList.toggle('muted', !skill.description);

    const sections = [];
    const requires = Array.isArray(skill.requires) ? skill.requires : [];
    const yields = Array.isArray(skill.yields) ? skill.yields : [];
    if (requires.length) sections.push(h('h4', { text: 'Requires' }), h('ul', { class: 'reqs' }, requires.map(fmtRequirement)));
    if (yields.length) sections.push(h('h4', { text: 'Yields' }), h('ul', { class: 'reqs' }, yields.map(fmtRequirement)));
    const deps = [...model.out.get(name)].sort();
    const users = [...model.inc.get(name)].sort();
    sections.push(h('h4', null, 'Depends on ', h('span', { class: 'muted', text: String(deps.length) })));
    sections.push(deps.length ? h('ul', { class: 'chips' }, deps.map((d) => chip(d))) : h('p', { class: 'muted small', text: 'nothing: a leaf' }));
    sections.push(h('h4', null, 'Needed by ', h('span', { class: 'muted', text: String(users.length) })));
    sections.push(users.length ? h('ul', { class: 'chips' }, users.map((u) => chip(u, 'user'))) : h('p', { class: 'muted small', text: 'no skill' }));
    $('selected-sections').replaceChildren(...sections);

    const closure = [...closureOf(model, name)].sort((a, b) => {
      const la = model.layer.get(a);
      const lb = model.layer.get(b);
      return lb - la || a.localeCompare(b);
    });
    $('closure-count').textContent = plural(closure.length, 'skill') + ', deepest first';
    $('closure').replaceChildren(...closure.map((c) => chip(c)));
  }

  // ---------------------------------------------------------------- running skills on the graph

  function applyRunClasses() {
    for (const [name, g] of state.nodes) {
      const recent = state.recent.get(name);
      g.classList.toggle('running', state.running.has(name));
      g.classList.toggle('finished', !!recent && recent.cls === 'finished' && !state.running.has(name));
      g.classList.toggle('failed', !!recent && recent.cls === 'failed' && !state.running.has(name));
    }
  }

  // The bot's clock for when something happened, never later than now.
  function eventTime(event) {
    return typeof event.time === 'number' && event.time > 0 ? Math.min(event.time, Date.now()) : Date.now();
  }

  function markStarted(name, at) {
    state.running.set(name, (state.running.get(name) || 0) + 1);
    if (!state.runningSince.has(name)) state.runningSince.set(name, at);
    applyRunClassesFor(name);
    updateNowRunning();
  }

  // A run that ended a while ago (one replayed to a page opened late) shows no mark.
  function markEnded(name, cls, at) {
    const count = (state.running.get(name) || 0) - 1;
    if (count > 0) state.running.set(name, count);
    else {
      state.running.delete(name);
      state.runningSince.delete(name);
    }
    const left = RECENT_MS - (Date.now() - at);
    if (left > 0) {
      const previous = state.recent.get(name);
      if (previous) clearTimeout(previous.timer);
      const timer = setTimeout(() => {
        state.recent.delete(name);
        applyRunClassesFor(name);
      }, left);
      state.recent.set(name, { cls, timer });
    }
    applyRunClassesFor(name);
    updateNowRunning();
  }

  function applyRunClassesFor(name) {
    const g = state.nodes.get(name);
    if (!g) return;
    const recent = state.recent.get(name);
    const running = state.running.has(name);
    g.classList.toggle('running', running);
    g.classList.toggle('finished', !running && !!recent && recent.cls === 'finished');
    g.classList.toggle('failed', !running && !!recent && recent.cls === 'failed');
  }

  function updateNowRunning() {
    const box = $('now-running');
    const names = [...state.runningSince.keys()];
    if (!names.length) {
      box.hidden = true;
      box.textContent = '';
      return;
    }
    const newest = names[names.length - 1];
    const seconds = (Date.now() - state.runningSince.get(newest)) / 1000;
    box.hidden = false;
    box.replaceChildren(
      h('span', { class: 'spinner' }),
      h('b', { text: newest }),
      h('span', { class: 'muted', text: ' ' + fmtSeconds(seconds) + (names.length > 1 ? ' · ' + names.length + ' running' : '') }),
    );
    box.onclick = () => select(newest, { scroll: true });
  }
  setInterval(updateNowRunning, 250);

  // ---------------------------------------------------------------- plan and agent

  const STATE_ICONS = { pending: '○', running: '◐', done: '✓', failed: '✕' };

  function renderPlan(event) {
    const steps = Array.isArray(event.steps) ? event.steps : [];
    state.plan = { skill: event.skill, steps: [] };
    $('plan-skill').textContent = (event.skill ? 'for ' + event.skill + ' · ' : '') + plural(steps.length, 'step');
    $('plan-empty').hidden = steps.length > 0;
    const items = steps.map((step, index) => {
      const runs = typeof step.runs === 'number' ? step.runs : 1;
      const chain = Array.isArray(step.chain) ? step.chain.join(' → ') : step.chain ? short(step.chain, 200) : '';
      const provides = Array.isArray(step.provides) ? step.provides : [];
      const li = h('li', { dataset: { skill: String(step.skill), state: 'pending' }, title: chain ? 'chain: ' + chain : null },
        h('span', { class: 'state-icon', 'aria-hidden': 'true', text: STATE_ICONS.pending }),
        h('div', { class: 'step-main' },
          h('div', { class: 'step-line' },
            h('span', { class: 'step-index', text: String(index + 1) }),
            h('a', { class: 'step-skill', href: '#skill=' + encodeURIComponent(step.skill), text: String(step.skill) }),
            h('span', { class: 'runs', text: '×' + runs }),
            step.batch ? h('span', { class: 'tag', text: 'batch' }) : null,
            h('span', { class: 'progress muted' })),
          provides.length ? h('div', { class: 'provides' }, provides.map((p) => h('span', null,
            h('b', { text: fmtItem(p.item) }), ' ' + (p.had != null ? p.had : '?') + ' → ' + (p.needed != null ? p.needed : '?')))) : null,
          chain ? h('div', { class: 'chain', text: chain }) : null));
      li.querySelector('.step-skill').addEventListener('click', (e) => { e.preventDefault(); select(step.skill, { scroll: true }); });
      const entry = { skill: String(step.skill), runs, done: 0, li };
      state.plan.steps.push(entry);
      return li;
    });
    $('plan-steps').replaceChildren(...items);
    $('plan-steps').closest('.panel-body').scrollTop = 0;
  }

  function setStepState(entry, value) {
    entry.li.dataset.state = value;
    entry.li.querySelector('.state-icon').textContent = STATE_ICONS[value] || '';
    const progress = entry.li.querySelector('.progress');
    progress.textContent = entry.runs > 1 ? entry.done + '/' + entry.runs : '';
  }

  function planStarted(name) {
    if (!state.plan) return;
    const steps = state.plan.steps;
    const entry = steps.find((s) => s.skill === name && (s.li.dataset.state === 'pending' || s.li.dataset.state === 'running'))
      || steps.find((s) => s.skill === name && s.li.dataset.state === 'done' && s.done < s.runs);
    if (entry) {
      setStepState(entry, 'running');
      scrollWithin(entry.li.closest('.panel-body'), entry.li);
    }
  }

  function planEnded(name, ok) {
    if (!state.plan) return;
    const steps = state.plan.steps;
    const entry = steps.find((s) => s.skill === name && s.li.dataset.state === 'running')
      || steps.find((s) => s.skill === name && s.li.dataset.state === 'pending');
    if (!entry) return;
    if (ok) entry.done += 1;
    setStepState(entry, ok ? 'done' : 'failed');
  }

  // Brings `child` into view inside the scrolling `box` only (scrollIntoView would also move
  // the page, whose overflow is hidden).
  function scrollWithin(box, child) {
    if (!box) return;
    const boxRect = box.getBoundingClientRect();
    const rect = child.getBoundingClientRect();
    if (rect.top < boxRect.top) box.scrollTop -= boxRect.top - rect.top + 4;
    else if (rect.bottom > boxRect.bottom) box.scrollTop += rect.bottom - boxRect.bottom + 4;
  }

  function showAgent(rowId, content) {
    $('agent').hidden = false;
    $(rowId + '-row').hidden = false;
    $(rowId).replaceChildren(...[].concat(content).filter(Boolean));
  }

  function iterationTag(event) {
    return typeof event.iteration === 'number' ? h('span', { class: 'tag', text: '#' + event.iteration }) : null;
  }

  // ---------------------------------------------------------------- inventory

  function renderInventory() {
    const items = state.inventory || {};
    const previous = state.previousInventory;
    const entries = Object.entries(items).filter(([, count]) => typeof count === 'number');
    if (state.inventorySort === 'count') entries.sort((a, b) => b[1] - a[1] || a[0].localeCompare(b[0]));
    else entries.sort((a, b) => a[0].localeCompare(b[0]));
    const total = entries.reduce((sum, [, count]) => sum + count, 0);
    $('inventory-summary').textContent = entries.length ? plural(entries.length, 'kind') + ' · ' + total + ' items' : '';
    $('inventory-empty').hidden = entries.length > 0;
    $('inventory-empty').textContent = state.inventory ? 'The inventory is empty.' : 'No inventory seen yet.';
    $('inventory-list').replaceChildren(...entries.map(([name, count]) => {
      const before = previous ? previous[name] || 0 : count;
      const delta = count - before;
      return h('li', { dataset: { item: name }, class: delta > 0 ? 'up' : delta < 0 ? 'down' : null, title: name },
        h('span', { class: 'item-name', text: name }),
        delta ? h('span', { class: 'delta', text: (delta > 0 ? '+' : '') + delta }) : null,
        h('span', { class: 'item-count', text: String(count) }));
    }));
  }

  // ---------------------------------------------------------------- the event log

  function summarize(event) {
    const skill = typeof event.skill === 'string' ? event.skill : null;
    switch (event.type) {
      case 'hello':
        return {
          text: [event.mode, event.username && 'as ' + event.username, event.server && 'on ' + event.server,
            typeof event.skills === 'number' && plural(event.skills, 'skill'),
            Array.isArray(event.commands) && 'commands: ' + (event.commands.join(', ') || 'none')].filter(Boolean).join(' · '),
        };
      case 'plan': {
        const steps = Array.isArray(event.steps) ? event.steps : [];
        return {
          skill,
          text: skill + ': ' + plural(steps.length, 'step') + (steps.length ? ' — ' + steps.map((s) => s.skill + (s.runs > 1 ? ' ×' + s.runs : '')).join(', ') : ''),
        };
      }
      case 'skill_started':
        return { skill, text: skill + (Array.isArray(event.args) && event.args.length ? ' ' + short(event.args, 80) : '') };
      case 'skill_finished': {
        const chat = Array.isArray(event.chat) && event.chat.length ? ' · chat: ' + short(event.chat.join(' / '), 80) : '';
        const result = event.result !== undefined && event.result !== null ? ' → ' + short(event.result, 60) : '';
        return { skill, level: 'ok', text: skill + ' ' + fmtSeconds(event.seconds) + result + chat };
      }
      case 'skill_failed': {
        const error = event.error || {};
        const where = error.file ? ' (' + error.file + (error.line ? ':' + error.line + (error.column ? ':' + error.column : '') : '') + ')' : '';
        return {
          skill,
          level: 'error',
          text: skill + ' ' + (error.kind || 'failed') + ' after ' + fmtSeconds(event.seconds) + ': ' + short(error.message, 140) + where,
        };
      }
      case 'inventory': {
        const entries = Object.entries(event.items || {});
        const total = entries.reduce((sum, [, c]) => sum + (typeof c === 'number' ? c : 0), 0);
        const before = state.previousInventory;
        let change = '';
        if (before) {
          const names = new Set([...Object.keys(before), ...entries.map(([n]) => n)]);
          const diffs = [];
          for (const name of names) {
            const d = ((event.items || {})[name] || 0) - (before[name] || 0);
            if (d) diffs.push((d > 0 ? '+' : '') + d + ' ' + name);
          }
          change = diffs.length ? ' · ' + short(diffs.join(', '), 110) : ' · no change';
        }
        return { text: plural(entries.length, 'kind') + ', ' + plural(total, 'item') + change };
      }
      case 'chat':
        return { level: 'chat', text: (event.username ? '<' + event.username + '> ' : '[server] ') + short(event.message, 240) };
      case 'task':
        return { skill, text: (typeof event.iteration === 'number' ? '#' + event.iteration + ' ' : '') + short(event.task, 160) + (skill ? ' (skill ' + skill + ')' : '') };
      case 'choice': {
        const candidates = Array.isArray(event.candidates) ? event.candidates.slice(0, 3)
          .map((c) => (c.name || c.skill) + (typeof c.score === 'number' ? ' ' + c.score.toFixed(2) : '')).join(', ') : '';
        return {
          skill,
          text: (typeof event.iteration === 'number' ? '#' + event.iteration + ' ' : '') + skill + (Array.isArray(event.args) && event.args.length ? ' ' + short(event.args, 60) : '')
            + (event.chosen_by ? ' by ' + event.chosen_by : '') + (candidates ? ' · candidates ' + candidates : ''),
        };
      }
      case 'verdict':
        return {
          level: event.success ? 'ok' : 'error',
          text: (typeof event.iteration === 'number' ? '#' + event.iteration + ' ' : '') + (event.success ? 'success' : 'failure') + (event.critique ? ': ' + short(event.critique, 160) : ''),
        };
      case 'observation': {
        const obs = event.observation || {};
        const keys = typeof obs === 'object' ? Object.keys(obs).join(', ') : '';
        return { text: (typeof event.iteration === 'number' ? '#' + event.iteration + ' ' : '') + (keys ? keys : short(obs, 100)) };
      }
      case 'reload': {
        const changed = Array.isArray(event.changed) ? event.changed : [];
        const problems = Array.isArray(event.problems) ? event.problems : [];
        return {
          level: event.outcome === 'reload_rejected' ? 'error' : event.outcome === 'reloaded' ? 'ok' : null,
          text: event.outcome + (event.cause ? ' (' + event.cause + ')' : '') + (changed.length ? ' · changed ' + short(changed.join(', '), 100) : '')
            + (problems.length ? ' · ' + plural(problems.length, 'problem') + ': ' + short(problems.join('; '), 120) : ''),
        };
      }
      case 'run_ended': {
        const completed = Array.isArray(event.completed) ? event.completed.length : 0;
        const failed = Array.isArray(event.failed) ? event.failed.length : 0;
        return {
          level: event.goal_met ? 'ok' : 'warn',
          text: (event.goal_met ? 'goal met' : 'goal not met') + (event.ended ? ' · ' + event.ended : '') + ' · ' + plural(event.iterations || 0, 'iteration')
            + ' · ' + completed + ' completed, ' + failed + ' failed',
        };
      }
      case 'dropped':
        return { level: 'warn', text: 'dropped ' + plural(event.count || 0, 'event') + ' (this viewer fell behind)' };
      case 'reply':
        return {
          level: event.ok ? 'ok' : 'error',
          text: (event.command || 'command') + ': ' + (event.ok ? 'ok' : 'refused') + (event.message ? ' · ' + short(event.message, 200) : '')
            + (event.id != null ? ' (id ' + short(event.id, 20) + ')' : ''),
        };
      default:
        return { skill, text: short(Object.fromEntries(Object.entries(event).filter(([k]) => !['type', 'seq', 'time'].includes(k))), 160) };
    }
  }

  function addLogEntry(entry) {
    const log = $('log');
    log.prepend(entry);
    while (log.childElementCount > LOG_MAX) log.lastElementChild.remove();
    matchLogFilter(entry);
    $('log-count').textContent = String(log.childElementCount);
  }

  function logEvent(event, summary) {
    const type = String(event.type);
    const entry = h('div', {
      class: 'event' + (summary.level ? ' ' + summary.level : ''),
      dataset: { type },
      title: event.seq ? 'seq ' + event.seq : null,
    },
      h('span', { class: 'time', text: fmtTime(event.time) }), ' ',
      h('span', { class: 'type', text: type }), ' ',
      h('span', { class: 'summary', text: summary.text || '' }));
    if (summary.skill) entry.dataset.skill = summary.skill;
    entry.addEventListener('click', (e) => {
      if (e.target.closest('pre')) return;
      const open = entry.querySelector('pre');
      if (open) { open.remove(); entry.classList.remove('open'); return; }
      let text;
      try { text = JSON.stringify(event, null, 2); } catch (_) { text = String(event); }
      entry.append(h('pre', { text }));
      entry.classList.add('open');
      if (summary.skill && state.model && state.model.byName.has(summary.skill)) select(summary.skill, { scroll: true });
    });
    addLogEntry(entry);
  }

  // The page's own lines (sent commands, connection changes): not events, so not `.event`.
  function note(level, text) {
    const entry = h('div', { class: 'note ' + level },
      h('span', { class: 'time', text: fmtTime(Date.now()) }), ' ',
      h('span', { class: 'type', text: level === 'error' ? 'page error' : 'page' }), ' ',
      h('span', { class: 'summary', text }));
    if (document.readyState !== 'loading' && $('log')) addLogEntry(entry);
  }

  function matchLogFilter(entry) {
    const filter = $('log-filter').value.trim().toLowerCase();
    entry.hidden = !!filter && !entry.textContent.toLowerCase().includes(filter);
  }

  // ---------------------------------------------------------------- events

  // The bot replays its latest events to each viewer that connects, so a page that reconnects
  // gets some it has seen: those (the same seq at the same time) are applied again, to rebuild
  // what is running, but not logged twice. A restarted bot counts seq from 1 at other times.
  const seen = new Map();
  function seenBefore(event) {
    if (typeof event.seq !== 'number' || event.seq <= 0) return false;
    if (seen.get(event.seq) === event.time) return true;
    seen.set(event.seq, event.time);
    if (seen.size > 4096) seen.delete(seen.keys().next().value);
    return false;
  }

  function onEvent(event) {
    const replayed = seenBefore(event);
    if (!replayed) {
      state.events += 1;
      $('event-count').textContent = String(state.events);
    }
    const summary = summarize(event);
    switch (event.type) {
      case 'hello':
        state.hello = event;
        $('mode').textContent = event.mode || '–';
        $('username').textContent = event.username || '–';
        $('server').textContent = event.server || '–';
        if (typeof event.skills === 'number' && !state.model) $('skill-count').textContent = String(event.skills);
        state.commands = Array.isArray(event.commands) ? event.commands : null;
        // Commands this mode does not take stay clickable (the bot says why in its reply), but look it.
        for (const id of ['stop', 'reload', 'run-selected']) {
          const command = id === 'run-selected' ? 'run' : id;
          $(id).classList.toggle('unsupported', !!state.commands && !state.commands.includes(command));
        }
        // A bot whose skills are loaded now, where the graph could not be had before.
        if (state.model ? typeof event.skills === 'number' && event.skills > 0 && event.skills !== state.model.byName.size : !graphLoading) loadGraph();
        break;
      case 'plan':
        renderPlan(event);
        break;
      case 'skill_started':
        markStarted(event.skill, eventTime(event));
        planStarted(event.skill);
        break;
      case 'skill_finished':
        markEnded(event.skill, 'finished', eventTime(event));
        planEnded(event.skill, true);
        break;
      case 'skill_failed':
        markEnded(event.skill, 'failed', eventTime(event));
        planEnded(event.skill, false);
        break;
      case 'inventory':
        state.previousInventory = state.inventory;
        state.inventory = event.items && typeof event.items === 'object' ? event.items : {};
        renderInventory();
        break;
      case 'task':
        showAgent('agent-task', [iterationTag(event), h('span', { text: String(event.task || '') }),
          event.skill ? h('span', { class: 'muted', text: ' · skill ' + event.skill }) : null]);
        break;
      case 'choice': {
        const candidates = Array.isArray(event.candidates) ? event.candidates.slice(0, 4) : [];
        showAgent('agent-choice', [iterationTag(event), h('b', { text: String(event.skill || '') }),
          Array.isArray(event.args) && event.args.length ? h('span', { class: 'mono', text: ' ' + short(event.args, 60) }) : null,
          event.chosen_by ? h('span', { class: 'muted', text: ' by ' + event.chosen_by }) : null,
          candidates.length ? h('div', { class: 'candidates muted' }, candidates.map((c) =>
            h('span', { text: (c.name || c.skill) + (typeof c.score === 'number' ? ' ' + c.score.toFixed(2) : '') }))) : null]);
        break;
      }
      case 'verdict':
        showAgent('agent-verdict', [iterationTag(event),
          h('span', { class: event.success ? 'good' : 'bad', text: event.success ? 'success' : 'failure' }),
          event.critique ? h('div', { class: 'critique', text: String(event.critique) }) : null]);
        break;
      case 'run_ended':
        showAgent('agent-run', [h('span', { class: event.goal_met ? 'good' : 'bad', text: event.goal_met ? 'goal met' : 'goal not met' }),
          h('span', { class: 'muted', text: ' · ' + summary.text.split(' · ').slice(1).join(' · ') })]);
        break;
      case 'reload':
        if (event.outcome === 'reloaded' && !replayed) loadGraph();
        break;
      default:
        break;
    }
    if (!replayed) logEvent(event, summary);
  }

  // ---------------------------------------------------------------- graph loading

  let graphRequest = 0;
  let graphRetry = null;
  let graphLoading = false;

  async function loadGraph() {
    const mine = ++graphRequest;
    clearTimeout(graphRetry);
    graphLoading = true;
    try {
      const response = await fetch(new URL('graph.json' + TOKEN_QUERY, location.href), { cache: 'no-store' });
      if (!response.ok) throw new Error('HTTP ' + response.status + ' ' + (await response.text()).trim());
      const json = await response.json();
      if (mine !== graphRequest) return;
      setModel(json);
    } catch (err) {
      if (mine !== graphRequest) return;
      if (!state.model) {
        $('graph').replaceChildren(h('div', { class: 'placeholder' }, 'The skill graph is not available yet (' + (err.message || err) + '); trying again…'));
      }
      note('warn', 'graph.json: ' + (err.message || err));
      graphRetry = setTimeout(loadGraph, GRAPH_RETRY_MS);
    } finally {
      if (mine === graphRequest) graphLoading = false;
    }
  }

  // ---------------------------------------------------------------- the WebSocket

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

  function connect() {
    clearTimeout(reconnectTimer);
    clearInterval(countdownTimer);
    setConnection('connecting');
    const url = new URL('events' + TOKEN_QUERY, location.href);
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

  function send(command) {
    if (!socket || socket.readyState !== WebSocket.OPEN) {
      note('error', 'not connected: ' + command.command + ' was not sent');
      return false;
    }
    socket.send(JSON.stringify(command));
    note('info', 'sent ' + command.command + (command.skill ? ' ' + command.skill : '') + (command.args && command.args.length ? ' ' + short(command.args, 60) : ''));
    return true;
  }

  // ---------------------------------------------------------------- filter

  function applyFilter(jump) {
    const text = $('filter').value.trim().toLowerCase();
    const matches = [];
    for (const [name, g] of state.nodes) {
      const match = !!text && name.toLowerCase().includes(text);
      g.classList.toggle('match', match);
      if (match) matches.push(name);
    }
    if (svg) svg.classList.toggle('filtering', !!text);
    $('filter-count').textContent = text ? plural(matches.length, 'match', 'matches') : '';
    if (!matches.length) return null;
    matches.sort((a, b) => {
      const rank = (n) => (n.toLowerCase() === text ? 0 : n.toLowerCase().startsWith(text) ? 1 : 2);
      return rank(a) - rank(b) || a.length - b.length || a.localeCompare(b);
    });
    if (jump) scrollToNode(matches[0]);
    return matches[0];
  }

  // ---------------------------------------------------------------- wiring

  function start() {
    $('stop').addEventListener('click', () => send({ command: 'stop' }));
    $('reload').addEventListener('click', () => send({ command: 'reload' }));
    $('run-selected').addEventListener('click', () => {
      if (!state.selected) return;
      const raw = $('run-args').value.trim();
      let args = [];
      if (raw) {
        try {
          args = JSON.parse(raw);
        } catch (_) {
          args = null;
        }
        if (!Array.isArray(args)) {
          $('run-args').classList.add('invalid');
          note('error', 'the arguments are not a JSON array: ' + raw);
          return;
        }
      }
      $('run-args').classList.remove('invalid');
      send({ command: 'run', skill: state.selected, args });
    });
    $('run-args').addEventListener('input', () => $('run-args').classList.remove('invalid'));

    $('filter').addEventListener('input', () => applyFilter(true));
    $('filter').addEventListener('keydown', (event) => {
      if (event.key === 'Enter') {
        const best = applyFilter(false);
        if (best) select(best, { scroll: true });
      } else if (event.key === 'Escape') {
        $('filter').value = '';
        applyFilter(false);
      }
    });
    document.addEventListener('keydown', (event) => {
      if (event.key === 'Escape' && document.activeElement === document.body) select(null);
      if (event.key === '/' && document.activeElement === document.body) {
        event.preventDefault();
        $('filter').focus();
      }
    });

    $('log-filter').addEventListener('input', () => {
      for (const entry of $('log').children) matchLogFilter(entry);
    });
    $('log-clear').addEventListener('click', () => {
      $('log').replaceChildren();
      $('log-count').textContent = '0';
    });
    $('inventory-sort').addEventListener('click', () => {
      state.inventorySort = state.inventorySort === 'name' ? 'count' : 'name';
      $('inventory-sort').textContent = 'by ' + state.inventorySort;
      renderInventory();
    });

    setupPanZoom();
    loadGraph();
    connect();
  }

  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
