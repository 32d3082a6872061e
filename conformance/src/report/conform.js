(function () {
  'use strict';
  var root = document.documentElement;
  var rank = { 'pass': 0, 'untested': 1, 'not-supported': 2, 'fail': 3 };

  function el(tag, attrs, content) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (content !== undefined) e.textContent = String(content);
    return e;
  }
  function frameLabel(f) { return f === null ? 'stream' : String(f); }

  function show(details, stream, row, frame, cell) {
    var selected = document.querySelectorAll('td.cell.selected');
    Array.prototype.forEach.call(selected, function (c) { c.classList.remove('selected'); });
    cell.classList.add('selected');
    details.textContent = '';
    details.hidden = false;
    details.appendChild(el('h3', {}, stream.name + ', ' + row.name + ', frame ' + frameLabel(frame)));
    var table = el('table', { id: 'details-table' });
    var head = el('tr');
    ['key', 'expected', 'actual', 'verdict'].forEach(function (h) { head.appendChild(el('th', {}, h)); });
    table.appendChild(el('thead')).appendChild(head);
    var body = table.appendChild(el('tbody'));
    row.frames[frameLabel(frame)].forEach(function (c) {
      var tr = el('tr', { 'class': 'v-' + c.verdict });
      tr.appendChild(el('td', {}, c.key));
      tr.appendChild(el('td', {}, c.expected));
      tr.appendChild(el('td', {}, c.actual));
      var v = el('td');
      v.appendChild(el('span', { 'class': 'badge v-' + c.verdict }, c.verdict));
      tr.appendChild(v);
      body.appendChild(tr);
    });
    details.appendChild(table);
  }

  function grid(stream, details) {
    var rows = [], byName = {}, frames = {}, hasStream = false;
    stream.checks.forEach(function (c) {
      var name = c.kind + ' ' + c.component;
      var row = byName[name];
      if (!row) { row = byName[name] = { name: name, frames: {} }; rows.push(row); }
      var label = frameLabel(c.frame);
      (row.frames[label] = row.frames[label] || []).push(c);
      if (c.frame === null) hasStream = true; else frames[c.frame] = true;
    });
    var columns = Object.keys(frames).map(Number).sort(function (a, b) { return a - b; });
    if (hasStream) columns.unshift(null);
    var box = el('div', { 'class': 'grid-box' });
    if (!rows.length) { box.appendChild(el('p', { 'class': 'note' }, 'No check.')); return box; }
    var table = el('table', { 'class': 'grid', 'data-stream': stream.name });
    var head = el('tr');
    head.appendChild(el('th', {}, 'kind, component \u2193 / frame \u2192'));
    columns.forEach(function (f) { head.appendChild(el('th', {}, frameLabel(f))); });
    table.appendChild(el('thead')).appendChild(head);
    var body = table.appendChild(el('tbody'));
    rows.forEach(function (row) {
      var tr = el('tr');
      tr.appendChild(el('th', { 'class': 'row' }, row.name));
      columns.forEach(function (f) {
        var checks = row.frames[frameLabel(f)];
        if (!checks) { tr.appendChild(el('td', { 'class': 'cell empty' })); return; }
        var worst = 'pass';
        checks.forEach(function (c) { if (rank[c.verdict] > rank[worst]) worst = c.verdict; });
        var td = el('td', {
          'class': 'cell v-' + worst, 'tabindex': '0', 'data-row': row.name,
          'data-frame': frameLabel(f), 'data-verdict': worst,
          'title': row.name + ', frame ' + frameLabel(f) + ': ' + checks.length + ' checks, ' + worst
        });
        var open = function () { show(details, stream, row, f, td); };
        td.addEventListener('click', open);
        td.addEventListener('keydown', function (e) { if (e.key === 'Enter') open(); });
        tr.appendChild(td);
      });
      body.appendChild(tr);
    });
    box.appendChild(table);
    return box;
  }

  try {
    var data = JSON.parse(document.getElementById('v3c-conformance').textContent);
    var details = document.getElementById('details');
    var overview = document.querySelector('#overview tbody');
    var container = document.getElementById('streams');
    data.streams.forEach(function (s, i) {
      var tr = el('tr', { 'class': 'v-' + s.verdict });
      var name = el('td');
      name.appendChild(el('a', { href: '#stream-' + i }, s.name));
      tr.appendChild(name);
      var v = el('td');
      v.appendChild(el('span', { 'class': 'badge v-' + s.verdict }, s.verdict));
      tr.appendChild(v);
      ['pass', 'fail', 'not-supported', 'untested'].forEach(function (k) {
        tr.appendChild(el('td', { 'class': 'num' }, s.counts[k]));
      });
      tr.appendChild(el('td', { 'class': 'num' }, s.seconds.toFixed(2)));
      tr.appendChild(el('td', { 'class': 'reason' }, s.reason));
      overview.appendChild(tr);

      var section = el('section', { id: 'stream-' + i, 'class': 'stream' });
      var h = el('h2', {}, s.name + ' ');
      h.appendChild(el('span', { 'class': 'badge v-' + s.verdict }, s.verdict));
      section.appendChild(h);
      if (s.reason) section.appendChild(el('p', { 'class': 'reason' }, s.reason));
      section.appendChild(grid(s, details));
      container.appendChild(section);
    });
    root.setAttribute('data-report', 'drawn');
  } catch (e) {
    var p = document.getElementById('report-error');
    p.hidden = false;
    p.textContent = 'The report could not be drawn: ' + e.message;
    root.setAttribute('data-report', 'failed');
  }
})();
