#include "i2a/web/page.h"

namespace i2a::web {
namespace {

const char* const kPage = R"PAGE(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>instruct2act</title>
<style>
body{font-family:sans-serif;margin:1em 2em;color:#222}
h1{font-size:1.4em;margin:.2em 0 .6em}h2{font-size:1.1em;border-bottom:1px solid #ccc;margin:1em 0 .5em}
.row{display:flex;gap:2em;align-items:flex-start;flex-wrap:wrap}
/* the workspace column holds the top view at three times its size */
.col{flex:1 1 420px;min-width:420px}.col.workspace{flex:0 0 800px}
label{margin-right:1em}
select,input,button{font-size:1em}
button{margin:.2em .4em .2em 0}
textarea{width:100%;box-sizing:border-box;font-size:.95em}
textarea#program{font-family:monospace;height:18em;white-space:pre}
img.px{image-rendering:pixelated}
.prompt{height:3.5em;vertical-align:middle;border:1px solid #999;margin:0 .2em}
#instruction-view{font-size:1.15em;min-height:2em}
.view{position:relative;display:inline-block;margin-right:1em;vertical-align:top}
.view img{display:block;border:1px solid #999}
.pointing #top{cursor:crosshair;outline:3px solid #36c}
.marker{position:absolute;transform:translate(-50%,-50%);width:1.6em;height:1.6em;border-radius:50%;
background:#e33;color:#fff;font-weight:bold;text-align:center;line-height:1.6em;border:2px solid #fff;
pointer-events:none;font-size:.9em}
.caption{font-size:.85em;color:#444}
#error{color:#b00;font-weight:bold;white-space:pre-wrap;min-height:1.2em}
#program-error{color:#b00;white-space:pre-wrap}
table.listing{border-collapse:collapse;font-family:monospace;font-size:.9em}
table.listing td{padding:0 .6em;white-space:pre}td.ln{color:#999;text-align:right}
tr.errline td{background:#fdd}
#outcome{font-size:1.2em;padding:.3em .7em;border-radius:4px;display:inline-block;margin:.3em 0}
.success{background:#d8f5d8}.failure{background:#fbd9d9}.running{background:#eef}
#segmentations img,#chosen img{border:1px solid #999;margin:.2em}
#chosen figure{display:inline-block;margin:.2em .5em .2em 0;text-align:center}
#chosen img{height:64px;background:#000}
ol#actions{font-family:monospace;font-size:.85em}
#looking h4{margin:.6em 0 .2em}
#looking ol{margin:.2em 0;padding-left:1.4em;font-size:.9em}
#looking li img{display:block;height:96px;border:1px solid #999;margin:.2em 0}
.verdict{padding:.2em .5em;border-radius:4px;margin:.3em 0;display:inline-block}
.verdict.done{background:#d8f5d8}.verdict.unmet{background:#fbd9d9}.verdict.error{background:#fde8c8}
pre.replan{background:#f4f4f8;border-left:3px solid #36c;padding:.4em;white-space:pre-wrap;font-size:.85em}
pre.answer-program{background:#f8f8f8;padding:.4em;font-size:.85em;white-space:pre-wrap}
.hidden{display:none}
</style>
</head>
<body>
<h1>instruct2act</h1>
<div>
<label>task <select id="task"></select></label>
<label>level <select id="level"></select></label>
<label>seed <input id="seed" type="number" min="0" value="0" style="width:7em"></label>
<label>modality <select id="modality">
<option value="multi">multimodal</option><option value="text">text</option>
<option value="pointing">pointing</option></select></label>
<button id="show">Show</button>
<span class="caption" id="writer"></span>
</div>
<div id="error"></div>
<div class="row">
<div class="col workspace">
<h2>Instruction</h2>
<p id="instruction-view"></p>
<textarea id="instruction" rows="2" aria-label="instruction"></textarea>
<h2>Workspace</h2>
<div class="view"><img id="top" class="px" alt="top view"><div id="markers"></div>
<div class="caption">top view</div></div>
<div class="view"><img id="front" class="px" alt="front view"><div class="caption">front view</div></div>
<div id="pointing-tools" class="hidden">
<p id="clicks-info"></p>
<button id="undo">Undo click</button><button id="clear">Clear clicks</button>
</div>
<h2>Watch</h2>
<div class="view"><img id="live" class="px" alt="the robot at work"><div class="caption">live</div></div>
<div id="outcome" class="hidden"></div>
<p><a id="trace-link" class="hidden" target="_blank">the episode's trace page</a></p>
<h3>Actions</h3><ol id="actions"></ol>
<h3>Segmentations</h3><div id="segmentations"></div>
<h3>Chosen objects</h3><div id="chosen"></div>
</div>
<div class="col">
<h2>Program</h2>
<button id="write">Write program</button><button id="run">Run</button>
<textarea id="program" spellcheck="false" aria-label="program"></textarea>
<div id="program-error"></div>
<table class="listing" id="program-listing"></table>
<h3>Looking again</h3>
<p class="caption">the checks the program makes on fresh views, its verify() verdict after main(),
and the follow-up the writer gets when the verdict is not done</p>
<div id="looking"></div>
</div>
</div>
<script>
'use strict';
const $ = (id) => document.getElementById(id);
const ZOOM = 3;
const state = { session: null, config: null, clicks: [], needed: 0, width: 0, height: 0, images: {}, previews: 0 };

async function api(path, body) {
  const init = body === undefined ? {} :
    { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) };
  const res = await fetch(path, init);
  let reply;
  try { reply = await res.json(); } catch (e) { reply = { error: 'HTTP ' + res.status }; }
  if (!res.ok) throw new Error(reply.error || ('HTTP ' + res.status));
  return reply;
}

function report(error) { $('error').textContent = error ? String(error.message || error) : ''; }

function escapeHtml(text) {
  return text.replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
}

// the instruction with each {placeholder} that has an image shown inline
function showInstruction() {
  const text = $('instruction').value;
  let html = '';
  let at = 0;
  for (const m of text.matchAll(/\{([^{}]*)\}/g)) {
    html += escapeHtml(text.slice(at, m.index));
    const src = state.images[m[1]];
    html += src ? '<img class="px prompt" alt="' + escapeHtml(m[1]) + '" title="' + escapeHtml(m[1]) +
      '" src="' + src + '">' : escapeHtml(m[0]);
    at = m.index + m[0].length;
  }
  $('instruction-view').innerHTML = html + escapeHtml(text.slice(at));
}

function episode() {
  return { session: state.session, task: $('task').value, level: $('level').value,
           seed: Number($('seed').value), modality: $('modality').value };
}

function fillLevels() {
  const task = state.config.tasks.find((t) => t.name === $('task').value);
  const keep = $('level').value;
  $('level').innerHTML = task.levels.map((l) => '<option>' + l + '</option>').join('');
  if (task.levels.includes(keep)) $('level').value = keep;
}

function drawClicks() {
  $('markers').innerHTML = state.clicks.map((c, i) =>
    '<div class="marker" style="left:' + (c.col + 0.5) * ZOOM + 'px;top:' + (c.row + 0.5) * ZOOM +
    'px">' + (i + 1) + '</div>').join('');
  $('clicks-info').textContent = 'Click the objects the instruction points at, in its order: ' +
    state.clicks.length + ' of ' + state.needed + ' clicked.';
}

async function show() {
  report(null);
  const pointing = $('modality').value === 'pointing';
  document.body.classList.toggle('pointing', pointing);
  $('pointing-tools').classList.toggle('hidden', !pointing);
  // only the latest choice is shown, however the answers come back
  const asked = ++state.previews;
  try {
    const p = await api('/api/preview', episode());
    if (asked !== state.previews) return;
    state.images = Object.fromEntries(p.images.map((i) => [i.name, i.image]));
    state.width = p.width; state.height = p.height; state.needed = p.clicks; state.clicks = [];
    $('instruction').value = p.instruction;
    showInstruction();
    for (const [id, src, w, h] of [['top', p.top, p.width, p.height], ['front', p.front, p.width, p.height]]) {
      $(id).src = src; $(id).style.width = w * ZOOM + 'px'; $(id).style.height = h * ZOOM + 'px';
    }
    $('live').src = p.top; $('live').style.width = p.width * 2 + 'px';
    drawClicks();
  } catch (e) { report(e); }
}

function showListing(program, line, error) {
  $('program-error').textContent = error ? error : '';
  if (!line) { $('program-listing').innerHTML = ''; return; }
  $('program-listing').innerHTML = program.split('\n').map((text, i) =>
    '<tr' + (i + 1 === line ? ' class="errline"' : '') + '><td class="ln">' + (i + 1) +
    '</td><td>' + escapeHtml(text) + '</td></tr>').join('');
}

function request() {
  const r = episode();
  r.instruction = $('instruction').value;
  if (r.modality === 'pointing') r.clicks = state.clicks;
  return r;
}

async function write() {
  report(null);
  showListing('', 0, '');
  try {
    const d = await api('/api/draft', request());
    $('program').value = d.program;
    if (d.error) showListing('', 0, d.error);
  } catch (e) { report(e); }
}

function setOutcome(text, kind) {
  $('outcome').textContent = text;
  $('outcome').className = kind;
}

// the part of "Looking again" that belongs to writer answer `attempt`, made when first needed
function answerBlock(attempt) {
  let block = document.querySelector('#looking .answer[data-attempt="' + attempt + '"]');
  if (!block) {
    block = document.createElement('div');
    block.className = 'answer'; block.dataset.attempt = attempt;
    block.innerHTML = '<h4>answer ' + attempt + '</h4><ol class="checks"></ol>';
    $('looking').appendChild(block);
  }
  return block;
}

function lastAnswerBlock() {
  const blocks = document.querySelectorAll('#looking .answer');
  return blocks.length ? blocks[blocks.length - 1] : answerBlock(1);
}

function showCheck(e) {
  const li = document.createElement('li');
  li.className = 'check';
  li.innerHTML = '<b>' + escapeHtml(e.function) + '</b>: ' + escapeHtml(e.looked) + ' &rarr; ' +
    '<span class="decided">' + escapeHtml(e.decided) + '</span>' +
    (e.overlay ? '<img class="px" alt="the masks ' + escapeHtml(e.function) + ' compared" src="' + e.overlay + '">' : '');
  lastAnswerBlock().querySelector('.checks').appendChild(li);
}

function showVerdict(e) {
  const div = document.createElement('div');
  const kind = e.done === true ? 'done' : e.done === false ? 'unmet' : 'error';
  div.className = 'verdict ' + kind;
  div.textContent = e.done === null ? 'verify() gave no verdict: ' + e.error :
    'verify(): ' + (e.done ? 'done' : 'not done') + (e.why ? ': ' + e.why : '');
  answerBlock(e.attempt).appendChild(div);
  if (e.done === false && e.seen.length) {
    const seen = document.createElement('ul');
    seen.className = 'seen caption';
    seen.innerHTML = e.seen.map((s) => '<li>' + escapeHtml(s) + '</li>').join('');
    answerBlock(e.attempt).appendChild(seen);
  }
}

function showReplan(e) {
  const block = answerBlock(e.attempt);
  const p = document.createElement('p');
  p.textContent = 'replanned: the writer is asked again with';
  const pre = document.createElement('pre');
  pre.className = 'replan'; pre.textContent = e.message;
  block.appendChild(p); block.appendChild(pre);
}

// each answer's program, when the writer answered more than once
function showAnswers(answers) {
  if (!answers || answers.length < 2) return;
  answers.forEach((a, i) => {
    const block = answerBlock(i + 1);
    const pre = document.createElement('pre');
    pre.className = 'answer-program';
    pre.textContent = a.program === null ? '(no program)' : a.program;
    const p = document.createElement('p');
    p.className = 'caption';
    p.textContent = 'answer ' + (i + 1) + "'s program" + (a.error ? ', sent back: ' + a.error : '');
    block.appendChild(p); block.appendChild(pre);
  });
}

function showEvent(e) {
  if (e.type === 'start' || e.type === 'frame') $('live').src = e.type === 'start' ? e.top : e.image;
  else if (e.type === 'action') {
    const li = document.createElement('li'); li.textContent = e.action; $('actions').appendChild(li);
    $('live').src = e.top;
  } else if (e.type === 'segmentation') {
    const img = document.createElement('img');
    img.src = e.overlay; img.className = 'px'; img.alt = e.masks + ' masks'; img.title = img.alt;
    $('segmentations').appendChild(img);
  } else if (e.type === 'retrieval' && e.crop) {
    const f = document.createElement('figure');
    f.innerHTML = '<img class="px" src="' + e.crop + '"><figcaption>' + escapeHtml(e.query) +
      ' &rarr; ' + e.chosen + '</figcaption>';
    $('chosen').appendChild(f);
  } else if (e.type === 'ran' && !e.ok) {
    showListing($('program').value, e.line, e.error);
  } else if (e.type === 'program') {
    answerBlock(e.attempt);
  } else if (e.type === 'check') {
    showCheck(e);
  } else if (e.type === 'verified') {
    showVerdict(e);
  } else if (e.type === 'replan') {
    showReplan(e);
  } else if (e.type === 'finished') {
    showAnswers(e.answers);
    setOutcome(e.success ? 'success' : 'failure: ' + e.failure, e.success ? 'success' : 'failure');
    if (e.trace) { $('trace-link').href = e.trace; $('trace-link').classList.remove('hidden'); }
  }
}

async function run() {
  report(null);
  showListing('', 0, '');
  for (const id of ['actions', 'segmentations', 'chosen', 'looking']) $(id).innerHTML = '';
  $('trace-link').classList.add('hidden');
  setOutcome('', 'hidden');
  const r = request();
  if ($('program').value.trim()) r.program = $('program').value;
  $('run').disabled = true;
  try {
    await api('/api/run', r);
    setOutcome('running...', 'running');
    let from = 0;
    for (;;) {
      const page = await api('/api/events?session=' + state.session + '&from=' + from);
      page.events.forEach(showEvent);
      from = page.next;
      if (page.done) break;
      await new Promise((ok) => setTimeout(ok, 150));
    }
  } catch (e) {
    report(e);
    setOutcome('', 'hidden');
  } finally {
    $('run').disabled = false;
  }
}

$('top').addEventListener('click', (e) => {
  if ($('modality').value !== 'pointing') return;
  if (state.clicks.length >= state.needed) {
    report('All ' + state.needed + ' objects are clicked; undo or clear to change them.');
    return;
  }
  const rect = $('top').getBoundingClientRect();
  const col = Math.floor((e.clientX - rect.left - $('top').clientLeft) * state.width / $('top').clientWidth);
  const row = Math.floor((e.clientY - rect.top - $('top').clientTop) * state.height / $('top').clientHeight);
  state.clicks.push({ row, col });
  report(null);
  drawClicks();
});
$('undo').addEventListener('click', () => { state.clicks.pop(); drawClicks(); });
$('clear').addEventListener('click', () => { state.clicks = []; drawClicks(); });
$('instruction').addEventListener('input', showInstruction);
$('task').addEventListener('change', () => { fillLevels(); show(); });
for (const id of ['level', 'seed', 'modality']) $(id).addEventListener('change', show);
$('show').addEventListener('click', show);
$('write').addEventListener('click', write);
$('run').addEventListener('click', run);

(async () => {
  try {
    state.config = await api('/api/config');
    $('task').innerHTML = state.config.tasks.map((t) => '<option>' + t.name + '</option>').join('');
    $('seed').max = state.config.max_seed;
    $('writer').textContent = 'program writer: ' + state.config.writer.name +
      (state.config.writer.model ? ' (' + state.config.writer.model + ')' : '');
    fillLevels();
    state.session = (await api('/api/sessions', {})).session;
    await show();
    document.body.dataset.ready = 'yes';
  } catch (e) { report(e); }
})();
</script>
</body>
</html>
)PAGE";

}  // namespace

const std::string& PageHtml() {
  static const std::string page = kPage;
  return page;
}

}  // namespace i2a::web
