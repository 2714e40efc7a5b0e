// The skeleton view's 3D scene (three.js, WebGL): bones, joints, the target ball, the end point,
// the Jacobian arrows and the J Jᵀ ellipsoid, an orbiting camera. No solving and no widget here:
// reach_view.js feeds it joint points (the root's start, then every bone's end, length units).

import {
  AmbientLight, BufferGeometry, Color, Float32BufferAttribute, CylinderGeometry, DirectionalLight, Group,
  InstancedMesh, Line, LineBasicMaterial, Matrix4, Mesh, MeshBasicMaterial, MeshLambertMaterial,
  PerspectiveCamera, Plane, Quaternion, Raycaster, Scene, SphereGeometry,
  Vector2, Vector3, WebGLRenderer, ArrowHelper, GridHelper,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const BONE = new Color(0x8a8f98);
const CHAIN = new Color(0xe8710a);
const UP = new Vector3(0, 1, 0);

// Is WebGL drawn in software here (SwiftShader, llvmpipe: a machine or a headless browser without
// a GPU)? There 4x multisampling (antialias) costs about half of every frame, so it is left off:
// the edges are a little rougher, the pose follows the pointer. Read from the view's own first
// context (a separate probe context cost a page one more context in the GPU process) and
// remembered for the page's other views.
let software = null;
export function softwareGL(gl) {
  if (software !== null || !gl) return software === true;
  software = false;
  try {
    const ext = gl.getExtension("WEBGL_debug_renderer_info");
    const name = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    software = /swiftshader|llvmpipe|softpipe|software/i.test(name);
  } catch (e) {
    software = false;
  }
  return software;
}

// The view's WebGL renderer: without multisampling first; a GPU that draws in hardware gets a
// multisampled one instead (antialias is fixed when a context is made).
function makeRenderer() {
  const opts = { preserveDrawingBuffer: true };
  if (software === false) return new WebGLRenderer({ ...opts, antialias: true });
  const plain = new WebGLRenderer({ ...opts, antialias: false });
  if (softwareGL(plain.getContext())) return plain;
  plain.dispose();
  plain.forceContextLoss();
  return new WebGLRenderer({ ...opts, antialias: true });
}

// One material for every solid and one for every line, so that a frame needs two shader
// programs: each costs a software WebGL tens of milliseconds to compile at a page's first frame,
// all of it in the one GPU process the pages of a browser share. The solids are instanced meshes
// with a colour per instance (a single ball is a one-instance mesh placed by its own position).
function solid(geometry, color, count = 1) {
  const mesh = new InstancedMesh(geometry, new MeshLambertMaterial({ color: 0xffffff }), count);
  const c = new Color(color);
  for (let i = 0; i < count; i++) mesh.setColorAt(i, c);
  return mesh;
}

function line(points, color) {
  const g = new BufferGeometry().setFromPoints(points);
  const c = new Color(color);
  g.setAttribute("color", new Float32BufferAttribute(points.flatMap(() => [c.r, c.g, c.b]), 3));
  return new Line(g, new LineBasicMaterial({ vertexColors: true, toneMapped: false }));
}

export class SkeletonScene {
  constructor(model, host) {
    this.model = model;
    this.host = host;
    this.renderer = makeRenderer();
    this.software = softwareGL();
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xffffff, 1);
    this.canvas = this.renderer.domElement;
    this.canvas.className = "ikteach-canvas";
    this.canvas.setAttribute("role", "img");
    this.canvas.setAttribute("aria-label", "3D view of the skeleton: the chain in orange, the target as a red ball, the end point in blue");
    host.appendChild(this.canvas);
    this.scene = new Scene();
    this.scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(1, 2, 1.5);
    this.scene.add(sun);
    this.camera = new PerspectiveCamera(35, 1, 0.01, 1000);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener("change", () => this.draw("orbit"));
    this.frames = 0;
    this.pending = false;
    this.build();
  }

  size() {
    const lo = this.model.get("box").slice(0, 3), hi = this.model.get("box").slice(3, 6);
    return Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
  }

  build() {
    const segs = this.model.get("segs");
    const s = this.size();
    this.radius = 0.006 * s;
    const cyl = new CylinderGeometry(1, 1, 1, 8, 1, false);
    cyl.translate(0, 0.5, 0);
    this.bones = solid(cyl, BONE, segs.length);
    this.setChain(this.model.get("chain_bones"));
    this.scene.add(this.bones);
    const ball = new SphereGeometry(1, 16, 12);
    // the joints are a few pixels wide: 8 x 6 facets look as round as 16 x 12 and draw in half
    // the time in a software WebGL (where the joints were two thirds of a frame)
    this.joints = solid(new SphereGeometry(1, 8, 6), 0x555a63, segs.length + 1);
    this.scene.add(this.joints);
    this.target = solid(ball, 0xd62728);
    this.target.scale.setScalar(0.022 * s);
    this.hit = new Mesh(ball, new MeshBasicMaterial({ visible: false }));
    this.hit.scale.setScalar(0.05 * s);
    this.end = solid(ball, 0x1f77b4);
    this.end.scale.setScalar(0.014 * s);
    this.gap = line([new Vector3(), new Vector3()], 0x999999);
    this.ellipsoid = new Mesh(new SphereGeometry(1, 24, 16),
                              new MeshBasicMaterial({ color: 0x2ca02c, wireframe: true, transparent: true, opacity: 0.45 }));
    this.arrows = new Group();
    const lo = this.model.get("box").slice(0, 3);
    const floor = new GridHelper(2 * s, 10, 0xdddddd, 0xeeeeee);
    floor.position.set(0.5 * (lo[0] + this.model.get("box")[3]), lo[1], 0.5 * (lo[2] + this.model.get("box")[5]));
    this.scene.add(floor, this.target, this.hit, this.end, this.gap, this.ellipsoid, this.arrows);
    this.fitCamera();
  }

  fitCamera() {
    const b = this.model.get("box");
    const c = new Vector3((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2);
    const s = this.size();
    this.controls.target.copy(c);
    this.camera.position.set(c.x + 0.55 * s, c.y + 0.3 * s, c.z + 1.25 * s);
    this.camera.near = 0.01 * s;
    this.camera.far = 50 * s;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  resize(width) {
    const w = Math.max(120, Math.floor(width));
    const h = Math.floor(w * this.model.get("aspect"));
    // the same size again (the ResizeObserver's first call): setting it would clear the canvas
    // and cost a whole frame more at every page's start
    if (this.shape && this.shape[0] === w && this.shape[1] === h) return;
    this.shape = [w, h];
    this.renderer.setSize(w, h, true);
    this.rectStale = true;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.draw("resize");
  }

  // The chain's bones (indices): drawn orange and thicker (the kernel may change the chain).
  setChain(bones) {
    this.chainBones = bones;
    this.chain = new Set(bones);
    for (let i = 0; i < this.bones.count; i++) this.bones.setColorAt(i, this.chain.has(i) ? CHAIN : BONE);
    if (this.bones.instanceColor) this.bones.instanceColor.needsUpdate = true;
  }

  // The pose: every bone a cylinder from its parent's end point to its own, every joint a ball
  // (`pts`: the joint points, flat). The instance matrices are updated in place.
  setPose(pts) {
    const segs = this.model.get("segs");
    if (this.model.get("chain_bones") !== this.chainBones) this.setChain(this.model.get("chain_bones"));
    const m = new Matrix4(), q = new Quaternion(), s = new Vector3();
    const a = new Vector3(), b = new Vector3(), d = new Vector3();
    const r = this.radius;
    for (let i = 0; i < segs.length; i++) {
      a.fromArray(pts, 3 * segs[i]);
      b.fromArray(pts, 3 * (i + 1));
      d.subVectors(b, a);
      const len = d.length();
      q.setFromUnitVectors(UP, len > 0 ? d.divideScalar(len) : UP);
      const k = this.chain.has(i) ? 1.7 : 1.0;
      m.compose(a, q, s.set(r * k, Math.max(len, 1e-9), r * k));
      this.bones.setMatrixAt(i, m);
    }
    q.identity();
    s.setScalar(r * 1.3);
    for (let j = 0; j < segs.length + 1; j++) {
      m.compose(a.fromArray(pts, 3 * j), q, s);
      this.joints.setMatrixAt(j, m);
    }
    this.bones.instanceMatrix.needsUpdate = true;
    this.joints.instanceMatrix.needsUpdate = true;
    this.end.position.fromArray(pts, 3 * (this.model.get("end_bone") + 1));
    this.updateGap();
  }

  setTarget(t) {
    this.target.position.set(t[0], t[1], t[2]);
    this.hit.position.copy(this.target.position);
    this.updateGap();
  }

  updateGap() {
    const g = this.gap.geometry.attributes.position;
    g.setXYZ(0, this.end.position.x, this.end.position.y, this.end.position.z);
    g.setXYZ(1, this.target.position.x, this.target.position.y, this.target.position.z);
    g.needsUpdate = true;
  }

  setJacobian(jac, show, scale) {
    this.arrows.clear();
    if (!show) return;
    const n = jac.length / 3;
    for (let k = 0; k < n; k++) {
      const v = new Vector3(jac[3 * k], jac[3 * k + 1], jac[3 * k + 2]).multiplyScalar(scale);
      const len = v.length();
      if (len < 1e-12) continue;
      this.arrows.add(new ArrowHelper(v.clone().divideScalar(len), this.end.position.clone(), len, 0x9467bd,
                                      0.15 * len, 0.08 * len));
    }
  }

  setEllipsoid(axes, show, scale) {
    this.ellipsoid.visible = show && axes.length === 9;
    if (!this.ellipsoid.visible) return;
    const ax = [0, 1, 2].map((k) => new Vector3(axes[3 * k], axes[3 * k + 1], axes[3 * k + 2]).multiplyScalar(scale));
    const m = new Matrix4().makeBasis(ax[0], ax[1], ax[2]);
    m.setPosition(this.end.position);
    this.ellipsoid.matrixAutoUpdate = false;
    this.ellipsoid.matrix.copy(m);
  }

  // Render on the next animation frame (several changes in one frame draw once); `now`: render at
  // once (the caller runs in an animation frame already: the page's solve), and not again.
  draw(why, now = false) {
    this.why = why;
    if (now) {
      this.renderNow();
      return;
    }
    if (this.pending) return;
    this.pending = true;
    this.raf = requestAnimationFrame(() => this.renderNow());
  }

  renderNow() {
    if (this.pending) cancelAnimationFrame(this.raf);
    this.pending = false;
    this.renderer.render(this.scene, this.camera);
    this.frames += 1;
    const root = this.host.closest(".ikteach-view") || this.host;
    root.dataset.frames = String(this.frames);
    root.dispatchEvent(new CustomEvent("ikteach-rendered", { detail: { why: this.why, t: performance.now() } }));
  }

  // The canvas's box on screen (client pixels). Reading it makes the browser lay the page out
  // first when anything changed since the last frame (with a kernel: a widget a message updated),
  // so a drag reads it once, at the press, and again only after a scroll or a resize (`rectStale`).
  rect(cached = false) {
    if (!cached || !this.box || this.rectStale) {
      this.box = this.canvas.getBoundingClientRect();
      this.rectStale = false;
    }
    return this.box;
  }

  // The point under the pointer in the plane facing the camera through `through`, or null
  // (`cached`: the canvas's box read at the drag's press, see rect()).
  pointOnPlane(ev, through, cached = false) {
    const rect = this.rect(cached);
    const ndc = new Vector2(((ev.clientX - rect.left) / rect.width) * 2 - 1, -((ev.clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new Raycaster();
    ray.setFromCamera(ndc, this.camera);
    const n = new Vector3();
    this.camera.getWorldDirection(n);
    const plane = new Plane().setFromNormalAndCoplanarPoint(n, through);
    const out = new Vector3();
    return ray.ray.intersectPlane(plane, out) ? out : null;
  }

  // The unit vectors right and up of the plane facing the camera (world coordinates): the
  // directions the arrow keys move the target in.
  screenAxes() {
    const right = new Vector3(), up = new Vector3(), back = new Vector3();
    this.camera.updateMatrixWorld();
    this.camera.matrixWorld.extractBasis(right, up, back);
    return [right, up];
  }

  hitsTarget(ev) {
    const rect = this.rect();
    const ndc = new Vector2(((ev.clientX - rect.left) / rect.width) * 2 - 1, -((ev.clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new Raycaster();
    ray.setFromCamera(ndc, this.camera);
    return ray.intersectObject(this.hit, false).length > 0;
  }

  dispose() {
    this.controls.dispose();
    this.renderer.dispose();
  }
}

