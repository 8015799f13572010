/* Book behaviour fixes (loaded on every page through html_js_files in _config.yml). */

/* 1. Links in the title of a folded box. sphinx-togglebutton makes the whole title of a dropdown
   admonition a toggle; its handler looks for the button from the clicked element and, when the click
   lands on a link in the title ("Solution to Exercise 4.2"), finds none and throws
   "button is not defined". A click on a link in a title follows the link and leaves the fold alone:
   it is stopped in the capture phase, before it reaches the title's handler (the browser still
   follows the link, since nothing prevents the default action). */
document.addEventListener(
  "click",
  (event) => {
    const link = event.target.closest && event.target.closest("a[href]");
    if (link && link.closest(".admonition.toggle > .admonition-title, .admonition.dropdown > .admonition-title")) {
      event.stopPropagation();
    }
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

function bookTexToText(tex) {
  let t = tex.replace(/^\s*\\[(\[]|\\[)\]]\s*$/g, "");
  t = t.replace(/\\[()\[\]]/g, "");
  t = t.replace(/\\begin\{[a-z*]+\}|\\end\{[a-z*]+\}/g, " ");
  for (let i = 0; i < 4; i++) {
    t = t.replace(/\\[dt]?frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}/g, "($1)/($2)");
  }
  t = t.replace(/\\(?:mathbf|mathrm|mathit|mathfrak|mathbb|mathcal|operatorname|boldsymbol|text|textrm|hat|bar|tilde|vec)\s*\{([^{}]*)\}/g, "$1");
  t = t.replace(/\\(?:left|right|big|Big|bigg|Bigg)\b\s*/g, "");
  t = t.replace(/\\([a-zA-Z]+)/g, (m, name) => (name in bookTexSymbols ? bookTexSymbols[name] : name));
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
    // Code and output blocks are left in; their LaTeX outputs are math too.
    return htmlToText(doc.documentElement.outerHTML, anchor);
  };
});
