/* Book behaviour fixes (loaded on every page through html_js_files in _config.yml). */

/* 1. The title of a folded box (a solution, a dropdown) unfolds it, wherever it is clicked.
   sphinx-togglebutton makes the whole title a toggle, but its handler only knows four click targets
   (the title itself, the button and two parts of its icon). A solution's title is almost all link
   ("Solution to <a>Exercise 4.2 (The half turn)</a>"): a click on the link jumped to the exercise
   and left the solution folded, and a click on anything else in a title (math, a span inside the
   link) reached the handler with no button and threw "button is not defined". So every click in
   such a title is handled here, in the capture phase, before it reaches togglebutton's handler: it
   toggles the box. A link in the title is only followed with a modifier key or the middle button
   (open in a new tab); the exercise it names stands right above its solution. */
function bookToggleOf(title) {
  return title.querySelector(":scope > button.toggle-button, button.toggle-button");
}

function bookToggle(button) {
  if (typeof toggleHidden === "function") {
    toggleHidden(button); // togglebutton.js's own toggle (a global function)
    return;
  }
  const box = document.getElementById(button.dataset.target);
  if (!box) return;
  const hidden = box.classList.toggle("toggle-hidden");
  button.classList.toggle("toggle-button-hidden", hidden);
  button.setAttribute("aria-expanded", String(!hidden));
}

document.addEventListener(
  "click",
  (event) => {
    const title = event.target.closest &&
      event.target.closest(".admonition.toggle > .admonition-title, .admonition.dropdown > .admonition-title");
    if (!title) return;
    const button = bookToggleOf(title);
    if (!button) return;
    event.stopPropagation();
    const link = event.target.closest("a[href]");
    if (link && (event.ctrlKey || event.metaKey || event.shiftKey || event.altKey || event.button !== 0)) return;
    if (link) event.preventDefault();
    bookToggle(button);
  },
  true
);

/* 2. Search. Sphinx's search page fetches each result page to cut a snippet from it.
   - Over file:// Chromium blocks those fetches (every file is its own origin) and logs an error per
     result; the results themselves (from searchindex.js) still work. So from disk the snippets are
     switched off. `make serve` serves the book on http://127.0.0.1:8000 with snippets.
   - The snippet is the page's raw text, where math is TeX source (\(\theta\), \frac{..}{..}).
     Math is turned into readable plain text before the snippet is cut. */
// documentation_options.js declares DOCUMENTATION_OPTIONS with const: a global binding, not a window property.
if (window.location.protocol === "file:" && typeof DOCUMENTATION_OPTIONS !== "undefined") {
  DOCUMENTATION_OPTIONS.SHOW_SEARCH_SUMMARY = false;
}

const bookTexSymbols = {
  alpha: "α", beta: "β", gamma: "γ", delta: "δ", epsilon: "ε", varepsilon: "ε", theta: "θ",
  vartheta: "θ", lambda: "λ", mu: "μ", pi: "π", sigma: "σ", tau: "τ", phi: "φ", varphi: "φ",
  omega: "ω", Omega: "Ω", Delta: "Δ", Theta: "Θ", Phi: "Φ", Sigma: "Σ", times: "×", cdot: "·",
  le: "≤", leq: "≤", ge: "≥", geq: "≥", ne: "≠", neq: "≠", approx: "≈", to: "→", rightarrow: "→",
  mapsto: "↦", Rightarrow: "⇒", iff: "⇔", infty: "∞", pm: "±", mp: "∓", in: "∈", sum: "Σ",
  prod: "Π", partial: "∂", nabla: "∇", sqrt: "√", top: "ᵀ", circ: "∘", lVert: "‖", rVert: "‖",
  Vert: "‖", lvert: "|", rvert: "|", ldots: "…", cdots: "⋯", dots: "…", equiv: "≡", sim: "∼",
  lesssim: "≲", gtrsim: "≳", perp: "⊥", langle: "⟨", rangle: "⟩", ell: "ℓ",
};

const bookTexSilent = new Set(["mathbf", "mathrm", "mathit", "mathfrak", "mathbb", "mathcal", "boldsymbol",
  "operatorname", "displaystyle", "textstyle", "quad", "qquad", "text", "textrm", "hat", "bar", "tilde", "vec",
  "left", "right", "big", "Big", "bigg", "Bigg", "nonumber", "notag", "label"]);

function bookTexToText(tex) {
  let t = tex.replace(/^\s*\\[(\[]|\\[)\]]\s*$/g, "");
  t = t.replace(/\\[()\[\]]/g, "");
  t = t.replace(/\\begin\{[a-z*]+\}|\\end\{[a-z*]+\}/g, " ");
  // A row break first: read as a command, "\\C" would leave a backslash before "C".
  t = t.replace(/\\\\/g, "; ");
  for (let i = 0; i < 4; i++) {
    t = t.replace(/\\[dt]?frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}/g, "($1)/($2)");
  }
  t = t.replace(/\\(?:mathbf|mathrm|mathit|mathfrak|mathbb|mathcal|operatorname|boldsymbol|text|textrm|hat|bar|tilde|vec)\s*\{([^{}]*)\}/g, "$1");
  t = t.replace(/\\(?:left|right|big|Big|bigg|Bigg)\b\s*/g, "");
  // Font and spacing commands without braces (\mathbf v, \quad) print nothing; a symbol prints as itself.
  t = t.replace(/\\([a-zA-Z]+)/g, (m, name) =>
    name in bookTexSymbols ? bookTexSymbols[name] : bookTexSilent.has(name) ? "" : name);
  t = t.replace(/\\[,;:!> ]/g, " ").replace(/\\\\/g, "; ").replace(/\\([{}|&%#_$])/g, "$1");
  t = t.replace(/\^\{?ᵀ\}?/g, "ᵀ").replace(/[{}$&]/g, "");
  return t.replace(/\s+/g, " ").trim();
}

document.addEventListener("DOMContentLoaded", () => {
  if (typeof Search === "undefined" || !Search.htmlToText) return;
  const htmlToText = Search.htmlToText;
  Search.htmlToText = (htmlString, anchor) => {
    const doc = new DOMParser().parseFromString(htmlString, "text/html");
    doc.querySelectorAll("div.math, span.math").forEach((el) => {
      el.replaceWith(doc.createTextNode(" " + bookTexToText(el.textContent) + " "));
    });
    // Code cells' source is left out of the snippet: it is not prose, and TeX in a Python string
    // (show(r"R(\mathbf v)", ...)) would show as raw TeX. A word found only in code still finds the
    // page (the index holds it); the snippet then comes from the page's text. Outputs stay.
    doc.querySelectorAll("div.cell_input, div.highlight").forEach((el) => {
      if (!el.closest(".cell_output")) el.remove(); // printed outputs are div.highlight too
    });
    return htmlToText(doc.documentElement.outerHTML, anchor);
  };
});
