
(function () {
  'use strict';
  var doc = document, htmlRoot = doc.documentElement, errors = [];

  function reportError(msg) {
    errors.push(String(msg));
    htmlRoot.setAttribute('data-report', 'error');
    var box = doc.getElementById('report-error');
    if (box) {
      box.hidden = false;
      box.textContent = 'Part of the report could not be drawn: ' + errors.join('; ');
    }
  }
  window.addEventListener('error', function (ev) { reportError(ev.message); });

  function isObj(v) { return v !== null && typeof v === 'object' && !Array.isArray(v); }
  function isNum(v) { return typeof v === 'number' && isFinite(v); }
  function num(v) { return isNum(v) ? v : 0; }
  function arr(v) { return Array.isArray(v) ? v : []; }
  function own(o, k) { return Object.prototype.hasOwnProperty.call(o, k); }
  function get(o, k) { return isObj(o) && own(o, k) ? o[k] : undefined; }
  function str(v) {
    if (v === null || v === undefined) return '';
    return typeof v === 'string' ? v : JSON.stringify(v);
  }
  function group(n) {
    if (!isNum(n)) return str(n);
    if (Math.abs(n) < 1e21 && Math.floor(n) === n) {
      return String(n).replace(/\B(?=(\d{3})+(?!\d))/g, ',');
    }
    return String(Math.round(n * 1000) / 1000);
  }
  function si(n) {
    var steps = [[1e12, 'T'], [1e9, 'G'], [1e6, 'M'], [1e3, 'k']];
    for (var i = 0; i < steps.length; i++) {
      if (Math.abs(n) >= steps[i][0]) return String(Math.round(n / steps[i][0] * 100) / 100) + steps[i][1];
    }
    return String(Math.round(n * 100) / 100);
  }
  function pct(part, whole) {
    if (!isNum(part) || !isNum(whole) || whole <= 0) return 'n/a';
    var p = 100 * part / whole;
    return (p >= 10 || p === 0 ? p.toFixed(1) : p >= 0.1 ? p.toFixed(2) : p.toFixed(3)) + '%';
  }
  function r2(x) { return Math.round(x * 100) / 100; }
  function setAttrs(e, attrs) {
    if (attrs) Object.keys(attrs).forEach(function (k) { e.setAttribute(k, String(attrs[k])); });
    return e;
  }
  function h(tag, attrs, text) {
    var e = setAttrs(doc.createElement(tag), attrs);
    if (text !== undefined && text !== null) e.textContent = String(text);
    return e;
  }
  var svgNS = '';
  function s(tag, attrs, text) {
    var e = setAttrs(doc.createElementNS(svgNS, tag), attrs);
    if (text !== undefined && text !== null) e.textContent = String(text);
    return e;
  }
  function tip(e, text) { e.appendChild(s('title', null, text)); return e; }
  function niceStep(raw) {
    if (!(raw > 0)) return 1;
    var e = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / e;
    return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 2.5 ? 2.5 : f <= 5 ? 5 : 10) * e;
  }

  var data = null;
  try {
    var blob = doc.getElementById('v3c-stats');
    data = JSON.parse(blob ? blob.textContent : 'null');
  } catch (e) {
    reportError('the embedded stats document is not valid JSON (' + e.message + ')');
    return;
  }
  if (!isObj(data)) {
    reportError('the embedded document is not a JSON object');
    return;
  }
  var total = num(data.total_bits);
  var frames = arr(data.frames).filter(isObj);

  var PALETTE = new Map([['atlas', '#4e79a7'], ['common_atlas', '#76b7b2'], ['base_mesh', '#f28e2b'],
    ['displacement', '#edc948'], ['occupancy_video', '#59a14f'], ['geometry_video', '#e15759'],
    ['attribute_video', '#b07aa1'], ['packed_video', '#9c755f']]);
  var UNIT_COMPONENT = {V3C_AD: 'atlas', V3C_CAD: 'common_atlas', V3C_BMD: 'base_mesh',
    V3C_ADD: 'displacement', V3C_OVD: 'occupancy_video', V3C_GVD: 'geometry_video',
    V3C_AVD: 'attribute_video', V3C_PVD: 'packed_video'};
  function hueOf(hex) {
    var r = parseInt(hex.slice(1, 3), 16) / 255, g = parseInt(hex.slice(3, 5), 16) / 255,
      b = parseInt(hex.slice(5, 7), 16) / 255;
    var max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min;
    if (d === 0) return 0;
    var hue = max === r ? (g - b) / d + (g < b ? 6 : 0) : max === g ? (b - r) / d + 2 : (r - g) / d + 4;
    return hue * 60;
  }
  var EXTRA = ['#ff9da7', '#bab0ac', '#86bcb6', '#d37295', '#a0cbe8', '#8cd17d', '#499894'];

  function componentList() {
    var list = [], seen = new Set();
    function add(c) { if (typeof c === 'string' && !seen.has(c)) { seen.add(c); list.push(c); } }
    arr(data.components).forEach(add);
    frames.forEach(function (f) { if (isObj(f.components)) Object.keys(f.components).forEach(add); });
    return list;
  }
  var comps = componentList();
  var compColor = new Map();
  comps.forEach(function (c, i) { compColor.set(c, PALETTE.get(c) || EXTRA[i % EXTRA.length]); });
  function compBits(f, c) { var b = get(f.components, c); return isNum(b) && b > 0 ? b : 0; }

  function drawBars() {
    var svg = doc.getElementById('bar-chart');
    if (!svg) return;
    svgNS = svg.namespaceURI;
    var W = 1000, H = 380, ml = 70, mr = 12, mt = 14, mb = 46, pw = W - ml - mr, ph = H - mt - mb;
    var n = frames.length;
    svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
    var stacks = frames.map(function (f) {
      return comps.reduce(function (a, c) { return a + compBits(f, c); }, 0);
    });
    var maxv = stacks.reduce(function (a, b) { return Math.max(a, b); }, 0);
    var step = niceStep(maxv / 5), ticks = Math.max(1, Math.ceil(maxv / step)), ymax = ticks * step;
    var axis = s('g', {class: 'axis'});
    for (var k = 0; k <= ticks; k++) {
      var y = r2(mt + ph - k * step / ymax * ph);
      axis.appendChild(s('line', {x1: ml, x2: ml + pw, y1: y, y2: y, class: k === 0 ? 'baseline' : 'grid'}));
      axis.appendChild(s('text', {x: ml - 6, y: y + 4, 'text-anchor': 'end'}, si(k * step)));
    }
    axis.appendChild(s('text', {class: 'axis-label', transform: 'rotate(-90)', x: -(mt + ph / 2), y: 14,
      'text-anchor': 'middle'}, 'bits per frame'));
    axis.appendChild(s('text', {class: 'axis-label', x: ml + pw / 2, y: H - 6, 'text-anchor': 'middle'},
      'frame (output order)'));
    var band = pw / n, bw = Math.min(80, band >= 4 ? band * 0.8 : band);
    var every = 1;
    while (n / every > 20) every *= String(every).charAt(0) === '2' ? 2.5 : 2;
    function frameLabel(f, i) { return isNum(f.frame) ? f.frame : i; }
    for (var i = 0; i < n; i += every) {
      var x = r2(ml + (i + 0.5) * band);
      axis.appendChild(s('line', {x1: x, x2: x, y1: mt + ph, y2: mt + ph + 5, class: 'tick'}));
      axis.appendChild(s('text', {x: x, y: mt + ph + 17, 'text-anchor': 'middle'}, frameLabel(frames[i], i)));
    }
    svg.appendChild(axis);
    var bars = s('g', {class: 'bars'});
    frames.forEach(function (f, i) {
      var label = frameLabel(f, i), fbits = isNum(f.bits) ? f.bits : stacks[i];
      var col = s('g', {class: 'bar', 'data-frame': label});
      col.appendChild(tip(s('rect', {class: 'bar-bg', x: r2(ml + i * band), y: mt, width: r2(band), height: ph}),
        'frame ' + label + ': ' + group(fbits) + ' bits, ' + pct(fbits, total) + ' of the file'));
      var acc = 0, x0 = r2(ml + i * band + (band - bw) / 2);
      comps.forEach(function (c) {
        var b = compBits(f, c);
        if (!b) return;
        var y0 = mt + ph - (acc + b) / ymax * ph, hh = b / ymax * ph;
        acc += b;
        col.appendChild(tip(s('rect', {class: 'bar-seg', x: x0, y: r2(y0), width: r2(bw), height: r2(hh),
          fill: compColor.get(c), 'data-frame': label, 'data-component': c, 'data-bits': b}),
          'frame ' + label + ' \u2014 ' + c + '\n' + group(b) + ' bits: ' + pct(b, fbits) +
          ' of the frame, ' + pct(b, total) + ' of the file'));
      });
      bars.appendChild(col);
    });
    svg.appendChild(bars);
    var legend = doc.getElementById('bar-legend');
    if (!legend) return;
    if (!comps.length) legend.appendChild(h('li', {class: 'note'}, 'The frames list no components.'));
    comps.forEach(function (c) {
      var t = frames.reduce(function (a, f) { return a + compBits(f, c); }, 0);
      var li = h('li', {'data-component': c});
      var sw = h('span', {class: 'swatch'});
      sw.style.background = compColor.get(c);
      li.appendChild(sw);
      li.appendChild(h('span', null, c));
      li.appendChild(h('span', {class: 'muted'}, group(t) + ' bits (' + pct(t, total) + ')'));
      legend.appendChild(li);
    });
  }

  function squarify(items, x, y, w, h) {
    var sum = items.reduce(function (a, it) { return a + it.v; }, 0), out = [];
    if (!(sum > 0) || !(w > 0) || !(h > 0)) return out;
    var scale = w * h / sum, areas = items.map(function (it) { return it.v * scale; });
    function worst(rs, big, small, side) {
      return Math.max(side * side * big / (rs * rs), rs * rs / (side * side * small));
    }
    var i = 0;
    while (i < items.length) {
      var side = Math.min(w, h), rs = areas[i], j = i + 1;
      while (j < items.length &&
             worst(rs + areas[j], areas[i], areas[j], side) <= worst(rs, areas[i], areas[j - 1], side)) {
        rs += areas[j];
        j++;
      }
      var k, pos;
      if (w >= h) {
        var cw = rs / h;
        for (k = i, pos = y; k < j; k++) {
          out.push({it: items[k], x: x, y: pos, w: cw, h: areas[k] / cw});
          pos += areas[k] / cw;
        }
        x += cw;
        w -= cw;
      } else {
        var rh = rs / w;
        for (k = i, pos = x; k < j; k++) {
          out.push({it: items[k], x: pos, y: y, w: areas[k] / rh, h: rh});
          pos += areas[k] / rh;
        }
        y += rh;
        h -= rh;
      }
      i = j;
    }
    return out;
  }

  function prepTree(t, parent) {
    var name = typeof t.name === 'string' ? t.name : str(t.name) || '?';
    var n = {name: name, kind: str(t.kind), count: t.count, bits: Math.max(0, num(t.bits)), parent: parent,
      children: [], hue: 210};
    n.path = !parent || !parent.parent ? name : parent.path + ' / ' + name;
    arr(t.children).forEach(function (c) { if (isObj(c)) n.children.push(prepTree(c, n)); });
    n.children.sort(function (a, b) { return b.bits - a.bits; });
    return n;
  }
  function setHue(n, hue) { n.hue = hue; n.children.forEach(function (c) { setHue(c, hue); }); }

  function drawTreemap() {
    var svg = doc.getElementById('treemap');
    if (!svg || !isObj(data.tree)) return;
    svgNS = svg.namespaceURI;
    var W = 1000, H = 560, MAXREL = 4;
    svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
    var crumbs = doc.getElementById('treemap-path');
    var root = prepTree(data.tree, null);
    /* A unit type's boxes take the colour of its component in the bar chart. */
    root.children.forEach(function (c, i) {
      var fill = PALETTE.get(UNIT_COMPONENT[c.name]);
      c.fill = fill;
      setHue(c, fill ? hueOf(fill) : (205 + i * 137.508) % 360);
    });
    var current = root;

    function zoom(n) { if (n && n !== current) { current = n; render(); } }
    function color(n, rel) {
      if (rel === 1 && n.fill) return n.fill;
      return 'hsl(' + r2(n.hue) + ', 52%, ' + Math.min(93, 60 + 8 * (rel - 1)) + '%)';
    }
    function label(n, x, y, w, hh, header) {
      if (w < 24 || hh < 12) return;
      var max = Math.floor((w - 6) / 6.3);
      if (max < 2) return;
      var t = n.name.length > max ? n.name.slice(0, max - 1) + '\u2026' : n.name;
      svg.appendChild(s('text', {class: 'tm-label', x: r2(x + 3), y: r2(y + 12)}, t));
      if (!header && hh >= 28 && w >= 44) {
        svg.appendChild(s('text', {class: 'tm-sub', x: r2(x + 3), y: r2(y + 24)}, pct(n.bits, total)));
      }
    }
    function tipText(n, more) {
      var t = n.path + '\n' + group(n.bits) + ' bits, ' + pct(n.bits, total) + ' of the file';
      if (n.parent) t += ', ' + pct(n.bits, n.parent.bits) + ' of ' + n.parent.name;
      if (n.kind || isNum(n.count)) {
        t += '\n' + (n.kind || 'node') + (isNum(n.count) ? ', count ' + group(n.count) : '');
      }
      return t + (more ? '\n' + more : '');
    }
    function drawNode(n, x, y, w, hh, rel) {
      if (w < 0.5 || hh < 0.5) return;
      var kids = n.children.filter(function (c) { return c.bits > 0; });
      var cls = 'tm-node ' + (kids.length ? 'tm-group' : 'tm-leaf') + (rel === 0 ? ' tm-current' : '');
      var rect = s('rect', {class: cls, x: r2(x), y: r2(y), width: r2(w), height: r2(hh),
        'data-kind': n.kind, 'data-rel': rel});
      if (rel > 0) rect.setAttribute('fill', color(n, rel));
      tip(rect, tipText(n, rel === 0 ? (n.parent ? 'click to zoom out' : '') :
        kids.length ? 'click to zoom in' : ''));
      rect.addEventListener('click', function (ev) {
        ev.stopPropagation();
        if (rel === 0) zoom(n.parent);
        else if (kids.length) zoom(n);
        else zoom(n.parent);
      });
      svg.appendChild(rect);
      var head = rel === 0 ? 0 : 16, pad = rel === 0 ? 0 : 2;
      if (kids.length && rel < MAXREL && w > 2 * pad + 6 && hh > head + pad + 6) {
        if (rel > 0) label(n, x, y, w, head, true);
        layout(n, kids, x + pad, y + head, w - 2 * pad, hh - head - pad, rel);
      } else if (rel > 0 || !kids.length) {
        label(n, x, y, w, hh, false);
      }
    }
    function layout(n, kids, x, y, w, hh, rel) {
      var items = kids.map(function (c) { return {v: c.bits, node: c}; });
      var rest = n.bits - kids.reduce(function (a, c) { return a + c.bits; }, 0);
      if (rest > 0) items.push({v: rest, node: null});
      items.sort(function (a, b) { return b.v - a.v; });
      squarify(items, x, y, w, hh).forEach(function (p) {
        if (p.it.node) {
          drawNode(p.it.node, p.x, p.y, p.w, p.h, rel + 1);
          return;
        }
        if (p.w < 0.5 || p.h < 0.5) return;
        var r = s('rect', {class: 'tm-rest', x: r2(p.x), y: r2(p.y), width: r2(p.w), height: r2(p.h)});
        tip(r, n.path + ' (own bits)\n' + group(rest) + ' bits of ' + n.name + ' in none of its children, ' +
          pct(rest, total) + ' of the file');
        r.addEventListener('click', function (ev) { ev.stopPropagation(); zoom(n === current ? n.parent : n); });
        svg.appendChild(r);
      });
    }
    function render() {
      while (svg.firstChild) svg.removeChild(svg.firstChild);
      if (crumbs) {
        crumbs.textContent = '';
        var chain = [];
        for (var p = current; p; p = p.parent) chain.unshift(p);
        chain.forEach(function (c, i) {
          if (i > 0) crumbs.appendChild(h('span', {class: 'muted'}, '\u203A'));
          if (c === current) {
            crumbs.appendChild(h('span', {class: 'here'}, c.name));
          } else {
            var b = h('button', {type: 'button'}, c.name);
            b.addEventListener('click', function () { zoom(c); });
            crumbs.appendChild(b);
          }
        });
        crumbs.appendChild(h('span', {class: 'muted'}, '\u2003' + group(current.bits) + ' bits, ' +
          pct(current.bits, total) + ' of the file'));
      }
      drawNode(current, 0, 0, W, H, 0);
    }
    render();
  }

  var LIMIT = 1000;
  function entries(o) { return isObj(o) ? Object.keys(o).map(function (k) { return [k, o[k]]; }) : []; }
  function objectRows(o, keyName) {
    return entries(o).map(function (e) {
      var row = [[keyName, e[0]]];
      if (isObj(e[1])) entries(e[1]).forEach(function (f) { if (f[0] !== keyName) row.push(f); });
      else row.push(['value', e[1]]);
      return row;
    });
  }
  function scalar(v) {
    return v === null || v === undefined || typeof v !== 'object' ? (v === undefined ? null : v) : JSON.stringify(v);
  }
  function flatten(row) {
    var m = new Map();
    row.forEach(function (e) {
      if (isObj(e[1])) entries(e[1]).forEach(function (f) { m.set(e[0] + '.' + f[0], scalar(f[1])); });
      else m.set(e[0], scalar(e[1]));
    });
    return m;
  }
  function columnLabel(key) {
    var dot = key.indexOf('.');
    if (dot < 0) return key;
    var parent = key.slice(0, dot);
    return parent === 'components' || parent === 'types' ? key.slice(dot + 1) : key;
  }

  function buildTable(spec, rows) {
    var maps = rows.map(flatten), keys = [], seen = new Set();
    function add(k) { if (!seen.has(k)) { seen.add(k); keys.push(k); } }
    (spec.order || []).forEach(function (k) { if (maps.some(function (m) { return m.has(k); })) add(k); });
    maps.forEach(function (m) { m.forEach(function (v, k) { add(k); }); });
    var cols = keys.map(function (k) {
      var any = false, numeric = maps.every(function (m) {
        var v = m.get(k);
        if (isNum(v)) any = true;
        return v === null || v === undefined || isNum(v);
      });
      return {key: k, label: columnLabel(k), numeric: numeric && any,
        fraction: /(^|\.)(texture_)?occupancy$/.test(k)};
    });
    var bi = keys.indexOf('bits');
    if (bi >= 0 && cols[bi].numeric && total > 0) {
      cols.splice(bi + 1, 0, {key: null, label: '% of file', numeric: true, share: true});
    }
    var recs = maps.map(function (m, i) {
      return {i: i, vals: cols.map(function (c) {
        if (!c.share) { var v = m.get(c.key); return v === undefined ? null : v; }
        var b = m.get('bits');
        return isNum(b) ? 100 * b / total : null;
      })};
    });
    var sec = h('section', {id: 'sec-' + spec.id, class: 'table-section'});
    sec.appendChild(h('h2', null, spec.title));
    var info = h('p', {class: 'table-info'});
    var wrap = h('div', {class: 'scroll'});
    var table = h('table', {id: 'table-' + spec.id, class: 'data', 'data-rows': recs.length});
    var thead = h('thead'), hr = h('tr'), tbody = h('tbody');
    var state = {col: -1, desc: false, limit: LIMIT};
    var ths = cols.map(function (c, ci) {
      var th = h('th', {scope: 'col', tabindex: 0, 'aria-sort': 'none', 'data-col': c.share ? '%' : c.key,
        title: 'click to sort' + (c.key && c.key !== c.label ? ' (' + c.key + ')' : '')});
      /* A long name may break after its underscores and dots, so that wide tables fit. */
      c.label.split(/(?<=[_.])/).forEach(function (part, k) {
        if (k > 0) th.appendChild(doc.createElement('wbr'));
        th.appendChild(doc.createTextNode(part));
      });
      if (c.numeric) th.className = 'num';
      th.addEventListener('click', function () { sortBy(ci); });
      th.addEventListener('keydown', function (ev) {
        if (ev.key === 'Enter' || ev.key === ' ') { ev.preventDefault(); sortBy(ci); }
      });
      hr.appendChild(th);
      return th;
    });
    function empty(v) { return v === null || v === undefined || v === ''; }
    function sortBy(ci) {
      if (state.col === ci) state.desc = !state.desc;
      else { state.col = ci; state.desc = cols[ci].numeric; }
      var dir = state.desc ? -1 : 1, numeric = cols[ci].numeric;
      recs.sort(function (a, b) {
        var x = a.vals[ci], y = b.vals[ci], xe = empty(x), ye = empty(y);
        if (xe || ye) return xe === ye ? a.i - b.i : xe ? 1 : -1;
        var c = numeric ? x - y : String(x).localeCompare(String(y), 'en', {numeric: true});
        return c !== 0 ? dir * c : a.i - b.i;
      });
      ths.forEach(function (th, k) {
        th.setAttribute('aria-sort', k !== ci ? 'none' : state.desc ? 'descending' : 'ascending');
      });
      renderBody();
    }
    function renderBody() {
      var n = Math.min(recs.length, state.limit), frag = doc.createDocumentFragment();
      for (var i = 0; i < n; i++) {
        var tr = doc.createElement('tr'), vals = recs[i].vals;
        for (var ci = 0; ci < cols.length; ci++) {
          var v = vals[ci], td = doc.createElement('td');
          td.textContent = cols[ci].share ? (isNum(v) ? pct(v, 100) : '') :
            cols[ci].fraction ? (isNum(v) ? pct(v, 1) : '') : isNum(v) ? group(v) : str(v);
          if (cols[ci].numeric) td.className = 'num';
          tr.appendChild(td);
        }
        frag.appendChild(tr);
      }
      tbody.textContent = '';
      tbody.appendChild(frag);
      info.textContent = '';
      if (recs.length <= LIMIT) {
        info.textContent = group(recs.length) + (recs.length === 1 ? ' row' : ' rows') +
          '. Click a column header to sort.';
        return;
      }
      info.appendChild(doc.createTextNode(n < recs.length ?
        'Showing the first ' + group(n) + ' of ' + group(recs.length) + ' rows, in the current sort order ' +
        '(sort by a column to see other rows first).' :
        'Showing all ' + group(recs.length) + ' rows.'));
      var more = h('button', {type: 'button', class: 'show-all'},
        n < recs.length ? 'Show all ' + group(recs.length) + ' rows' : 'Show the first ' + group(LIMIT) + ' only');
      more.addEventListener('click', function () {
        state.limit = state.limit === LIMIT ? Infinity : LIMIT;
        renderBody();
      });
      info.appendChild(more);
    }
    thead.appendChild(hr);
    table.appendChild(thead);
    table.appendChild(tbody);
    wrap.appendChild(table);
    sec.appendChild(info);
    sec.appendChild(wrap);
    renderBody();
    return sec;
  }

  function drawTables() {
    var host = doc.getElementById('tables'), nav = doc.getElementById('report-nav');
    if (!host) return;
    var specs = [
      {id: 'unit-types', title: 'V3C unit types', rows: objectRows(data.by_unit_type, 'unit_type')},
      {id: 'nal-unit-types', title: 'NAL unit types', rows: arr(data.by_nal_unit_type).filter(isObj).map(entries)},
      {id: 'frames', title: 'Frames', rows: frames.map(entries),
        order: ['frame', 'bits'].concat(comps.map(function (c) { return 'components.' + c; }))},
      {id: 'groups', title: 'Groups of frames', rows: arr(data.groups).filter(isObj).map(entries)},
      {id: 'lifespans', title: 'Patch lifespans (frames lived, lineages)',
        rows: arr(data.patch_coherence && data.patch_coherence.lifespans).filter(isObj).map(entries)},
      {id: 'lods', title: 'Patches by level of detail', rows: arr(data.lods).filter(isObj).map(entries)},
      {id: 'pictures', title: 'Video pictures (decoding order)', rows: arr(data.pictures).filter(isObj).map(entries)},
      {id: 'patch-modes', title: 'Patch modes', rows: arr(data.patch_modes).filter(isObj).map(entries)},
      {id: 'tiles', title: 'Tiles', rows: arr(data.tiles).filter(isObj).map(entries)},
      {id: 'submeshes', title: 'Submeshes', rows: arr(data.submeshes).filter(isObj).map(entries)},
      {id: 'units', title: 'V3C units', rows: arr(data.units).filter(isObj).map(entries)}
    ];
    specs.forEach(function (spec) {
      if (!spec.rows.length) return;
      try {
        host.appendChild(buildTable(spec, spec.rows));
        if (nav) nav.appendChild(h('a', {href: '#sec-' + spec.id}, spec.title));
      } catch (e) {
        reportError('table ' + spec.id + ': ' + (e && e.message ? e.message : e));
      }
    });
  }

  [['bar chart', drawBars], ['treemap', drawTreemap], ['tables', drawTables]].forEach(function (part) {
    try {
      part[1]();
    } catch (e) {
      reportError(part[0] + ': ' + (e && e.message ? e.message : e));
    }
  });
  if (!errors.length) htmlRoot.setAttribute('data-report', 'drawn');
})();
