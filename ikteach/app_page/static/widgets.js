// widgets.js: the smallest widget manager that shows ikteach's reach panel without a kernel.
//
// `ikteach app` builds the panel once, in Python, and sends its widget state (state.json: the
// ipywidgets/anywidget models of the sliders, menus, buttons and the view). This file draws those
// controls as plain HTML elements (a <label> for each), keeps one model object per widget with the
// methods ipywidgets' and anywidget's views use (get, set, on, off, save_changes, send,
// widget_manager.get_model), and hands the reach view (an anywidget ES module: three.js + ik.js)
// its model; the view solves in the page. Nothing is sent back to the server.
//
// A person's change reaches listeners as `change:<key>` with `{updated_view: true}`, as in
// ipywidgets; a button click is `model.send({event: "click"})`, which the view takes over when
// there is no kernel.

const REF = /^IPY_MODEL_/;

export class Model {
  constructor(manager, id, entry) {
    this.widget_manager = manager;
    this.model_id = id;
    this.name = entry.model_name;
    this.module = entry.model_module;
    this.attributes = { ...(entry.state || {}) };
    this.handlers = new Map();
  }

  get(key) { return this.attributes[key]; }

  set(key, value, options = {}) {
    if (key !== null && typeof key === "object") {
      for (const [k, v] of Object.entries(key)) this.set(k, v, value || {});
      return this;
    }
    const old = this.attributes[key];
    const same = old === value || (typeof old === "object" && typeof value === "object"
      && JSON.stringify(old) === JSON.stringify(value));
    if (same) return this;
    this.attributes[key] = value;
    this.trigger(`change:${key}`, this, value, options);
    this.trigger("change", this, options);
    return this;
  }

  on(events, callback, context) {
    for (const ev of String(events).split(/\s+/).filter(Boolean)) {
      if (!this.handlers.has(ev)) this.handlers.set(ev, []);
      this.handlers.get(ev).push([callback, context]);
    }
    return this;
  }

  off(events, callback) {
    const names = events ? String(events).split(/\s+/) : [...this.handlers.keys()];
    for (const ev of names) {
      if (!callback) this.handlers.delete(ev);
      else this.handlers.set(ev, (this.handlers.get(ev) || []).filter(([cb]) => cb !== callback));
    }
    return this;
  }

  trigger(ev, ...args) {
    for (const [cb, ctx] of [...(this.handlers.get(ev) || [])]) cb.apply(ctx, args);
  }

  save_changes() {}            // no kernel to tell
  send() {}                    // a click goes nowhere unless the view takes the button over
}

const CSS_OF_LAYOUT = ["width", "max_width", "min_width", "height", "max_height", "min_height", "display",
  "flex_flow", "flex", "justify_content", "align_items", "align_self", "margin", "padding", "border",
  "overflow", "visibility", "order", "grid_area", "grid_template_columns", "grid_gap"];

function applyLayout(el, layout) {
  if (!layout) return;
  for (const key of CSS_OF_LAYOUT) {
    const v = layout.get(key);
    if (v !== null && v !== undefined && v !== "") el.style.setProperty(key.replace(/_/g, "-"), String(v));
  }
}

function labelled(model, input, kind) {
  const cls = `ikw-control widget-${kind}`;  // ipywidgets' class names, for CSS and tests alike
  const row = document.createElement("div");
  row.className = cls;
  const id = `ikw-${model.model_id}`;
  input.id = id;
  const label = document.createElement("label");
  label.htmlFor = id;
  label.textContent = model.get("description") || model.get("tooltip") || model.name.replace(/Model$/, "");
  row.append(label, input);
  return row;
}

function numberText(v, step) {
  if (typeof v !== "number" || !Number.isFinite(v)) return String(v);
  const digits = step && step < 1 ? Math.min(6, Math.ceil(-Math.log10(step)) + 1) : 0;
  return Number(v.toFixed(digits)).toString();
}

const VIEWS = {
  async BoxModel(m, mgr) {
    const el = document.createElement("div");
    el.className = m.name === "VBoxModel" ? "ikw-box" : "ikw-hbox";
    for (const ref of m.get("children") || []) el.append(await mgr.view(ref));
    return el;
  },

  SliderModel(m) {
    const input = document.createElement("input");
    input.type = "range";
    for (const k of ["min", "max", "step"]) input[k] = String(m.get(k));
    input.value = String(m.get("value"));
    const row = labelled(m, input, "slider");
    const out = document.createElement("output");
    out.className = "widget-readout";
    out.htmlFor = input.id;
    const show = () => { out.textContent = numberText(m.get("value"), m.get("step")); };
    show();
    row.append(out);
    const take = () => m.set("value", Number(input.value), { updated_view: true });
    input.addEventListener(m.get("continuous_update") === false ? "change" : "input", take);
    m.on("change:value", () => { if (Number(input.value) !== m.get("value")) input.value = String(m.get("value")); show(); });
    m.on("change:max change:min", () => { input.min = String(m.get("min")); input.max = String(m.get("max")); });
    m.on("change:disabled", () => { input.disabled = !!m.get("disabled"); });
    input.disabled = !!m.get("disabled");
    return row;
  },

  TextModel(m) {
    const input = document.createElement("input");
    input.type = "number";
    input.step = m.name.startsWith("Int") ? "1" : "any";
    input.value = String(m.get("value"));
    input.addEventListener("change", () => {
      const v = Number(input.value);
      if (input.value.trim() === "" || !Number.isFinite(v)) { input.value = String(m.get("value")); return; }
      m.set("value", m.name.startsWith("Int") ? Math.trunc(v) : v, { updated_view: true });
    });
    m.on("change:value", () => { input.value = String(m.get("value")); });
    return labelled(m, input, "text");
  },

  DropdownModel(m) {
    const select = document.createElement("select");
    (m.get("_options_labels") || []).forEach((label, i) => {
      const o = document.createElement("option");
      o.value = String(i);
      o.textContent = label;
      select.append(o);
    });
    select.value = String(m.get("index"));
    select.addEventListener("change", () => m.set("index", Number(select.value), { updated_view: true }));
    m.on("change:index", () => { select.value = String(m.get("index")); });
    return labelled(m, select, "dropdown");
  },

  CheckboxModel(m) {
    const input = document.createElement("input");
    input.type = "checkbox";
    input.checked = !!m.get("value");
    input.addEventListener("change", () => m.set("value", input.checked, { updated_view: true }));
    m.on("change:value", () => { input.checked = !!m.get("value"); });
    return labelled(m, input, "checkbox");
  },

  ButtonModel(m) {
    const b = document.createElement("button");
    b.type = "button";
    b.className = "ikw-button widget-button";
    b.textContent = m.get("description") || m.get("icon") || "button";
    if (m.get("tooltip")) b.title = m.get("tooltip");
    b.setAttribute("aria-label", m.get("description") || m.get("tooltip") || m.get("icon") || "button");
    b.addEventListener("click", () => m.send({ event: "click" }, {}));
    m.on("change:description", () => { b.textContent = m.get("description"); });
    return b;
  },

  HTMLModel(m) {
    const el = document.createElement("div");
    el.className = "ikw-html widget-html";
    el.innerHTML = m.get("value") || "";
    m.on("change:value", () => { el.innerHTML = m.get("value") || ""; });
    return el;
  },

  PlayModel(m) {
    const b = document.createElement("button");
    b.type = "button";
    b.className = "ikw-button";
    let timer = null;
    const label = () => { b.textContent = timer ? "❚❚ pause" : "▶ play"; b.setAttribute("aria-label", timer ? "pause" : "play the iterations"); };
    const halt = () => { clearInterval(timer); timer = null; label(); };
    const run = () => {
      if (timer) return;
      if (m.get("value") >= m.get("max")) m.set("value", m.get("min"), { updated_view: true });
      timer = setInterval(() => {
        const v = m.get("value") + (m.get("step") || 1);
        if (v > m.get("max")) { m.set("playing", false, { updated_view: true }); return; }
        m.set("value", v, { updated_view: true });
      }, m.get("interval") || 100);
      label();
    };
    // `playing` runs the timer, as in ipywidgets' Play: a click toggles it, and so does the reach
    // view (its *play* button makes the clip and sets it)
    m.on("change:playing", () => (m.get("playing") ? run() : halt()));
    b.addEventListener("click", () => m.set("playing", !timer, { updated_view: true }));
    label();
    if (m.get("playing")) run();
    return b;
  },
};
VIEWS.VBoxModel = VIEWS.HBoxModel = VIEWS.GridBoxModel = VIEWS.BoxModel;
VIEWS.FloatSliderModel = VIEWS.IntSliderModel = VIEWS.SliderModel;
VIEWS.FloatTextModel = VIEWS.IntTextModel = VIEWS.BoundedFloatTextModel = VIEWS.BoundedIntTextModel = VIEWS.TextModel;

export class Manager {
  constructor(state, base) {
    this.base = base;
    this.models = new Map(Object.entries(state).map(([id, entry]) => [id, new Model(this, id, entry)]));
    for (const m of this.models.values()) if (m.name === "LinkModel" || m.name === "DirectionalLinkModel") this.link(m);
  }

  get_model(id) {
    const m = this.models.get(String(id).replace(REF, ""));
    return m ? Promise.resolve(m) : Promise.reject(new Error(`no widget ${id} in the page's state`));
  }

  link(m) {   // jslink: the target follows the source (both ways for a Link)
    const [src, srcKey] = m.get("source") || [], [dst, dstKey] = m.get("target") || [];
    const a = this.models.get(String(src).replace(REF, "")), b = this.models.get(String(dst).replace(REF, ""));
    if (!a || !b) return;
    a.on(`change:${srcKey}`, (_, v, o) => b.set(dstKey, v, o));
    if (m.name === "LinkModel") b.on(`change:${dstKey}`, (_, v, o) => a.set(srcKey, v, o));
  }

  async anywidget(m) {
    const el = document.createElement("div");
    const css = m.get("_css");
    if (css && /\.css$/.test(css) && !document.querySelector(`link[data-ikw="${css}"]`)) {
      const link = Object.assign(document.createElement("link"), { rel: "stylesheet", href: new URL(css, this.base).href });
      link.dataset.ikw = css;
      document.head.append(link);
    }
    const mod = await import(new URL(m.get("_esm"), this.base).href);
    const widget = mod.default || mod;
    if (typeof widget.initialize === "function") await widget.initialize({ model: m });
    await widget.render({ model: m, el });
    return el;
  }

  async view(ref) {
    const m = await this.get_model(ref);
    let el;
    if (m.module === "anywidget") el = await this.anywidget(m);
    else if (VIEWS[m.name]) el = await VIEWS[m.name](m, this);
    else { el = document.createElement("div"); el.hidden = true; }
    if (m.get("layout")) applyLayout(el, await this.get_model(m.get("layout")));
    for (const cls of m.get("_dom_classes") || []) el.classList.add(cls);
    return el;
  }
}

/** Fetch the panel's state from `url` and draw it into `el` (a one-line message if that fails). */
export async function showPanel(el, url) {
  try {
    const res = await fetch(url, { cache: "no-cache" });
    if (!res.ok) throw new Error(`${url}: HTTP ${res.status}`);
    const doc = await res.json();
    const mgr = new Manager(doc.manager_state.state, new URL(url, document.baseURI));
    const view = await mgr.view(doc.view);
    el.replaceChildren(view);
    el.dataset.ready = "1";
    window.ikteachApp = { manager: mgr, skeleton: doc.skeleton };
  } catch (exc) {
    const p = document.createElement("p");
    p.className = "ikw-error";
    p.setAttribute("role", "alert");
    p.textContent = `The panel could not be shown: ${String(exc && exc.message || exc).split("\n")[0]}`;
    el.replaceChildren(p);
  } finally {
    el.setAttribute("aria-busy", "false");
  }
}
