// Style and scripts of the HTML report (html_assets.hpp).
#include "report/html_assets.hpp"

namespace graspbench::report {

const char* const kErrorCaptureJs = R"JS(
(function () {
  var errors = [];
  window.__reportErrors = errors;
  function flush() { if (document.body) document.body.setAttribute('data-errors', JSON.stringify(errors)); }
  window.__reportFlushErrors = flush;
  window.addEventListener('error', function (e) { errors.push('error: ' + (e.message || String(e))); flush(); });
  window.addEventListener('unhandledrejection', function (e) { errors.push('rejection: ' + String(e.reason)); flush(); });
  var original = console.error;
  console.error = function () {
    errors.push('console.error: ' + Array.prototype.map.call(arguments, String).join(' '));
    flush();
    return original.apply(console, arguments);
  };
  document.addEventListener('DOMContentLoaded', flush);
})();
)JS";

const char* const kReportCss = R"CSS(
body { font: 14px/1.4 system-ui, sans-serif; margin: 0 24px 40px; color: #222; max-width: 1500px; }
header h1 { margin: 16px 0 4px; font-size: 22px; }
.meta, .explain { color: #555; margin: 4px 0 10px; }
h2 { font-size: 17px; margin: 26px 0 6px; border-bottom: 1px solid #ddd; padding-bottom: 3px; }
table.data { border-collapse: collapse; font-size: 13px; }
table.data th, table.data td { border: 1px solid #ddd; padding: 3px 7px; }
table.data th { background: #f1f3f5; text-align: left; font-weight: 600; position: sticky; top: 0; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.overall td { font-weight: 600; background: #fbfbf3; }
.ci { color: #666; font-weight: normal; }
.wide { overflow-x: auto; }
.scroll { max-height: 420px; overflow: auto; display: inline-block; border: 1px solid #ddd; }
.filters { margin: 6px 0; }
.filters label { margin-right: 12px; }
figure { display: inline-block; margin: 8px 16px 8px 0; vertical-align: top; }
svg.chart { font: 12px system-ui, sans-serif; background: #fff; }
svg .chart-title { font-weight: 600; font-size: 13px; }
svg .axis-label { font-size: 12px; fill: #333; }
svg .note { fill: #555; font-size: 11px; }
svg .outlier { fill: #333; }
.outcome { padding: 0 4px; border-radius: 3px; background: #eee; }
.o-success { background: #c9ecd4; } .o-slipped { background: #f5e9b8; }
#viewer-wrap { display: inline-block; border: 1px solid #ccc; }
#viewer-canvas { display: block; }
#viewer-info { margin-bottom: 6px; font-weight: 600; }
tr.selected td { background: #dbeafe; }
body.viewer-only > header, body.viewer-only > section:not(#viewer) { display: none; }
)CSS";

const char* const kViewerJs = R"JS(
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('report-data').textContent);
  var rows = Array.prototype.slice.call(document.querySelectorAll('#records-table tbody tr'));

  function applyFilters() {
    var want = {};
    ['synthesizer', 'scene', 'outcome'].forEach(function (k) { want[k] = document.getElementById('filter-' + k).value; });
    var shown = 0;
    rows.forEach(function (tr) {
      var ok = Object.keys(want).every(function (k) { return !want[k] || tr.dataset[k] === want[k]; });
      tr.hidden = !ok;
      if (ok) ++shown;
    });
    document.getElementById('filter-count').textContent = shown + ' of ' + rows.length + ' records';
  }
  ['synthesizer', 'scene', 'outcome'].forEach(function (k) {
    document.getElementById('filter-' + k).addEventListener('change', applyFilters);
  });
  applyFilters();

  var canvas = document.getElementById('viewer-canvas');
  var renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.width, canvas.height, false);
  var camera = new THREE.PerspectiveCamera(40, canvas.width / canvas.height, 0.005, 50);
  camera.up.set(0, 0, 1);
  var controls = new THREE.OrbitControls(camera, canvas);
  var scene = null, traceNodes = null, targetNode = null, handNode = null;
  var OBJECT_COLOUR = 0xe8701a;

  function render() { if (scene) renderer.render(scene, camera); }
  controls.addEventListener('change', render);

  function matrix(m) { return new THREE.Matrix4().fromArray(m); }
  function place(node, m) { node.matrixAutoUpdate = false; node.matrix.copy(matrix(m)); return node; }

  function meshGeometry(key) {
    var m = data.meshes[key];
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(m.vertices, 3));
    g.setIndex(m.triangles);
    g.computeVertexNormals();
    return g;
  }

  function box(size, material) { return new THREE.Mesh(new THREE.BoxGeometry(size[0], size[1], size[2]), material); }

  // Palm and fingers in the grasp frame G (z: approach, y: closing), from the gripper file.
  function gripperNode(g, opening) {
    var group = new THREE.Group();
    var material = new THREE.MeshLambertMaterial({ color: 0x6f86a8, transparent: true, opacity: 0.55 });
    var palm = box(g.palm_size_m, material);
    palm.position.set(0, 0, -g.palm_offset_m - g.palm_size_m[2] / 2);
    group.add(palm);
    var parallel = g.type === 'parallel_jaw';
    var length = parallel ? g.finger_depth_m : g.proximal_length_m + g.distal_length_m;
    var width = g.width_m > 0 ? g.width_m : g.palm_size_m[0];
    // An under-actuated hand opens only to max_opening_m (bullet_check ignores the grasp's opening for it).
    var open = parallel ? (opening > 0 ? opening : g.max_opening_m) : g.max_opening_m;
    var t = g.finger_thickness_m;
    [-1, 1].forEach(function (side) {
      var finger = box([width, t, Math.max(length, 1e-3)], material);
      finger.position.set(0, side * (open / 2 + t / 2), -g.palm_offset_m + length / 2);
      group.add(finger);
    });
    var axes = new THREE.AxesHelper(Math.max(0.05, length));
    group.add(axes);
    return group;
  }

  function cloudNode(points) {
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    return new THREE.Points(g, new THREE.PointsMaterial({ color: 0x1f6fd1, size: 3, sizeAttenuation: false }));
  }

  function build(view) {
    var s = new THREE.Scene();
    s.background = new THREE.Color(0xffffff);
    s.add(new THREE.AmbientLight(0xffffff, 0.55));
    var sun = new THREE.DirectionalLight(0xffffff, 0.65);
    sun.position.set(1, -1.5, 3);
    s.add(sun);
    if (view.table) {
      var top = box(view.table.size_m, new THREE.MeshLambertMaterial({ color: 0xb9b9b9 }));
      top.position.set(0, 0, -view.table.size_m[2] / 2);
      s.add(place(new THREE.Group(), view.table.T).add(top));
    }
    view.obstacles.forEach(function (o) {
      var material = new THREE.MeshLambertMaterial({ color: 0x8a8a8a });
      var node = o.mesh ? new THREE.Mesh(meshGeometry(o.mesh), material) : box(o.size_m, material);
      s.add(place(node, o.T));
    });
    targetNode = null;
    view.objects.forEach(function (o) {
      var material = new THREE.MeshLambertMaterial({ color: o.target ? OBJECT_COLOUR : 0xa0a0c0 });
      var node = place(new THREE.Mesh(meshGeometry(o.mesh), material), o.T);
      s.add(node);
      if (o.target) targetNode = node;
    });
    if (view.cloud) s.add(cloudNode(view.cloud));
    traceNodes = null;
    handNode = null;
    if (view.grasp && view.gripper && data.grippers[view.gripper]) {
      handNode = place(gripperNode(data.grippers[view.gripper], view.grasp.opening_width_m), view.grasp.T);
      s.add(handNode);
    }
    return s;
  }

  // The target object's box, over the whole replayed check when there is one (it gets lifted).
  function objectExtent(view) {
    var box3 = new THREE.Box3();
    if (!targetNode) return box3.setFromObject(scene);
    targetNode.updateMatrixWorld(true);
    box3.setFromObject(targetNode);
    if (view.trace) {
      targetNode.geometry.computeBoundingBox();
      var local = targetNode.geometry.boundingBox;
      view.trace.frames.forEach(function (f) {
        if (f.object) box3.union(local.clone().applyMatrix4(matrix(f.object)));
      });
    }
    return box3;
  }

  function frameCamera(box3) {
    var centre = box3.getCenter(new THREE.Vector3());
    var radius = Math.max(0.05, box3.getSize(new THREE.Vector3()).length() / 2);
    camera.position.copy(centre).add(new THREE.Vector3(1.0, -1.3, 0.9).normalize().multiplyScalar(radius * 4.2));
    controls.target.copy(centre);
    camera.updateProjectionMatrix();
    controls.update();
    return box3;
  }

  // Where the target object lands on the canvas, for tests and for the caption.
  function projectedBox(box3) {
    var min = [Infinity, Infinity], max = [-Infinity, -Infinity];
    for (var i = 0; i < 8; ++i) {
      var p = new THREE.Vector3(i & 1 ? box3.max.x : box3.min.x, i & 2 ? box3.max.y : box3.min.y,
                                i & 4 ? box3.max.z : box3.min.z).project(camera);
      var x = (p.x + 1) / 2 * canvas.width, y = (1 - p.y) / 2 * canvas.height;
      min = [Math.min(min[0], x), Math.min(min[1], y)];
      max = [Math.max(max[0], x), Math.max(max[1], y)];
    }
    return [min[0], min[1], max[0], max[1]].map(Math.round);
  }

  function show(index) {
    var view = data.views[index];
    if (!view) return;
    var r = data.records[index];
    scene = build(view);
    frameCamera(objectExtent(view));
    var box3 = targetNode ? new THREE.Box3().setFromObject(targetNode) : null;
    render();
    rows.forEach(function (tr) { tr.classList.toggle('selected', Number(tr.dataset.record) === index); });
    document.getElementById('viewer-info').textContent = '#' + index + ' · ' + r.synthesizer + ' · ' + r.scene +
      ' · trial ' + r.trial + ' · ' + r.outcome + (view.cloud ? ' · cloud: ' + view.cloud_points + ' points' : ' · no cloud');
    var rect = canvas.getBoundingClientRect();
    var b = box3 ? projectedBox(box3) : null;
    canvas.setAttribute('data-record', String(index));
    canvas.setAttribute('data-canvas-rect', JSON.stringify([rect.left + window.scrollX, rect.top + window.scrollY,
                                                            canvas.width, canvas.height]));
    if (b) canvas.setAttribute('data-object-box', JSON.stringify(b));
    if (b) canvas.setAttribute('data-object-box-start', JSON.stringify(b));
    setupTrace(view);
    document.body.setAttribute('data-viewer-ready', '1');
  }

  // Box sizes of the trace's links (palm, then pads or proximal/distal phalanges per finger), from
  // the gripper file as bullet_check builds them (docs/physics_check.md, "Gripper models").
  function linkSize(g, name, index) {
    if (name === 'palm') return g.palm_size_m;
    var width = g.width_m > 0 ? g.width_m : g.palm_size_m[0];
    if (g.type === 'parallel_jaw') return [width, g.finger_thickness_m, g.finger_depth_m];
    return [width, g.finger_thickness_m, (index - 1) % 2 === 0 ? g.proximal_length_m : g.distal_length_m];
  }

  function setupTrace(view) {
    var controlsNode = document.getElementById('trace-controls');
    controlsNode.hidden = !view.trace;
    if (!view.trace || !view.gripper) return;
    var g = data.grippers[view.gripper];
    var material = new THREE.MeshLambertMaterial({ color: 0x4a5f80, transparent: true, opacity: 0.75 });
    traceNodes = view.trace.links.map(function (name, i) {
      var node = box(linkSize(g, name, i), material);
      node.matrixAutoUpdate = false;
      node.visible = false;
      scene.add(node);
      return node;
    });
    var slider = document.getElementById('trace-slider');
    slider.max = String(view.trace.frames.length - 1);
    slider.value = '0';
    slider.oninput = function () { showFrame(view, Number(slider.value)); };
    canvas.setAttribute('data-trace-frames', String(view.trace.frames.length));
    canvas.setAttribute('data-replayed-outcome', view.trace.replayed_outcome);
  }

  function showFrame(view, k) {
    var f = view.trace.frames[k];
    if (f.object && targetNode) targetNode.matrix.copy(matrix(f.object));
    f.links.forEach(function (m, i) {
      if (!traceNodes[i] || !m) return;
      traceNodes[i].matrix.copy(matrix(m));
      traceNodes[i].visible = true;
    });
    if (handNode) handNode.visible = false;
    var run = data.records[view.record].outcome, replayed = view.trace.replayed_outcome;
    document.getElementById('trace-time').textContent = 't = ' + f.t.toFixed(3) + ' s · ' + f.phase +
      ' · replayed verdict: ' + replayed + (replayed === run ? '' : ' (the run: ' + run +
      '; a physics replay can diverge from the run)');
    render();
    if (targetNode) {
      targetNode.updateMatrixWorld(true);
      canvas.setAttribute('data-object-box', JSON.stringify(projectedBox(new THREE.Box3().setFromObject(targetNode))));
      canvas.setAttribute('data-trace-frame', String(k));
    }
  }

  document.querySelectorAll('button.view').forEach(function (b) {
    b.addEventListener('click', function () {
      show(Number(b.dataset.record));
      document.getElementById('viewer').scrollIntoView();
    });
  });

  var hash = {};
  location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
    if (!kv) return;
    var p = kv.split('=');
    hash[p[0]] = p.length > 1 ? decodeURIComponent(p[1]) : '';
  });
  if ('only' in hash) document.body.classList.add('viewer-only');
  var first = data.views.findIndex(function (v) { return v && v.grasp; });
  if (first < 0) first = data.views.findIndex(function (v) { return v; });
  var chosen = 'view' in hash ? Number(hash.view) : first;
  if (chosen >= 0) show(chosen);
  // #view=N&frame=K (or frame=last) opens the trace at frame K.
  var shown = data.views[chosen];
  if ('frame' in hash && shown && shown.trace) {
    var k = hash.frame === 'last' ? shown.trace.frames.length - 1 : Number(hash.frame);
    document.getElementById('trace-slider').value = String(k);
    showFrame(shown, k);
  }
  document.body.setAttribute('data-ready', '1');
  window.__reportFlushErrors();
})();
)JS";

}  // namespace graspbench::report
