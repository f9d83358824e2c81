// Typeset the book's mathematics at build time: MathJax 3 (mathjax-full, the same 3.2.2 the
// pages load for live previews) run once in node over every page Sphinx wrote, so a page ships
// its mathematics ready to show and no page loads MathJax to read.
//
//   node typeset.js OUTDIR PAGE.html ...        (run by book/_ext/typeset.py, build-finished)
//
// Each page is read, its mathematics found as the browser's MathJax found it (the whole
// document, the same TeX delimiters, the configuration given as JSON on stdin), and each
// formula typeset as SVG into its own file, _static/math/<hash of the SVG>.svg (one file for
// each distinct formula of the book, shared by the pages that show it).  In the page the
// formula becomes
//
//   <mjx-container class="MathJax" jax="SVG" [display="true"]>
//     <img class="c3-math dark-light" src="../_static/math/....svg" alt="θ̇₁² s₂" loading="lazy"
//          style="width: ..ex; height: ..ex; vertical-align: ..ex"></mjx-container>
//
// sized in ex of the surrounding text, so the line is laid out before the image arrives, and
// with the formula as a line of text (read off its MathML) for screen readers, for the search
// page's snippets and for copying.  The page is written back in place (a temporary file
// renamed over it).
//
// On stdout, one JSON object: {page: {math: n, errors: ["message", ...]}, ...}.  Exit status 1
// when a page cannot be read or written; TeX errors are reported, not fatal (the Python side
// turns them into Sphinx warnings, which -W makes fatal), and a page with one is not written.
"use strict";

const fs = require("fs");
const path = require("path");
const { mathjax } = require("mathjax-full/js/mathjax.js");
const { TeX } = require("mathjax-full/js/input/tex.js");
const crypto = require("crypto");
const { SVG } = require("mathjax-full/js/output/svg.js");
const { liteAdaptor } = require("mathjax-full/js/adaptors/liteAdaptor.js");
const { LiteParser } = require("mathjax-full/js/adaptors/lite/Parser.js");
const { RegisterHTMLHandler } = require("mathjax-full/js/handlers/html.js");
const { AllPackages } = require("mathjax-full/js/input/tex/AllPackages.js");

const FOLDER = path.join("_static", "math");
// Every TeX package but the two that hide mistakes: an unknown macro or a TeX error is then an
// error box (mjx-merror), reported, instead of red source text on the page.
const PACKAGES = AllPackages.filter((name) => !["noerrors", "noundefined"].includes(name));

// The lite parser re-escapes only '"' in attribute values it has already decoded, so
// href="?a=1&amp;b=2" (or a srcdoc holding HTML) would come back one level short: escape '&'
// and '<' too, so every attribute is written back as it was read.
class FaithfulParser extends LiteParser {
  protectAttribute(text) {
    return String(text).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/"/g, "&quot;");
  }
}

const adaptor = liteAdaptor();
adaptor.parser = new FaithfulParser();
RegisterHTMLHandler(adaptor);

// ---- A formula as a line of text, read off its MathML (the internal tree of MathJax). ----

const SUB = { 0: "₀", 1: "₁", 2: "₂", 3: "₃", 4: "₄", 5: "₅", 6: "₆", 7: "₇", 8: "₈", 9: "₉",
  "+": "₊", "-": "₋", "\u2212": "₋", "=": "₌", "(": "₍", ")": "₎" };
const SUP = { 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷", 8: "⁸", 9: "⁹",
  "+": "⁺", "-": "⁻", "\u2212": "⁻", "=": "⁼", "(": "⁽", ")": "⁾", "\u2032": "\u2032" };
// accents over a letter, as combining marks: dot, double dot, hat, bar, arrow, tilde
const ACCENT = { "\u02d9": "\u0307", ".": "\u0307", "\u00a8": "\u0308", "^": "\u0302",
  "\u02c6": "\u0302", "\u00af": "\u0304", "\u2192": "\u20d7", "~": "\u0303", "\u02dc": "\u0303" };
const SPACED = /^[=+\u2212<>\u2264\u2265\u2260\u2192\u00d7\u2248\u2261]$/;

function group(text) {
  return /^[\w\u0300-\u036f\u0370-\u03ff\u2070-\u209f\u00b2\u00b3\u00b9\u2202\u2113\u20d7]+$/u
    .test(text) ? text : `(${text})`;
}

function scripted(text, table, mark) {
  const chars = Array.from(text.trim());
  if (chars.length && chars.every((c) => table[c])) return chars.map((c) => table[c]).join("");
  return mark + group(text.trim());
}

function linear(node) {
  if (!node) return "";
  if (node.isToken) {
    const text = node.getText();
    if (node.kind !== "mo") return text;
    if (/^[\u2061-\u2064]$/.test(text)) return "";
    return SPACED.test(text) ? ` ${text} ` : text === "," ? ", " : text;
  }
  const kids = node.childNodes.map(linear);
  const at = (index) => kids[index] || "";
  switch (node.kind) {
    case "mspace": return " ";
    case "msub": return at(0) + scripted(at(node.sub), SUB, "_");
    case "msup": return at(0) + scripted(at(node.sup), SUP, "^");
    case "msubsup":
      return at(0) + scripted(at(node.sub), SUB, "_") + scripted(at(node.sup), SUP, "^");
    case "mfrac": return `(${group(at(0).trim())}/${group(at(1).trim())})`;
    case "msqrt": return `√${group(kids.join("").trim())}`;
    case "mroot": return `√[${at(1)}]${group(at(0).trim())}`;
    case "mover": {
      const over = at(node.over).trim();
      return ACCENT[over] ? at(0) + ACCENT[over] : at(0) + scripted(over, SUP, "^");
    }
    case "munder": {
      const under = at(node.under).trim();
      return /^[_\u0332\u203e\u00af\u2015\u2500]$/.test(under) ? at(0) : at(0) + scripted(under, SUB, "_");
    }
    case "munderover":
      return at(0) + scripted(at(node.under), SUB, "_") + scripted(at(node.over), SUP, "^");
    case "mtable": return kids.join("; ");
    case "mtr": case "mlabeledtr": return kids.join(" ");
    default: return factors(node.childNodes, kids);
  }
}

/** A row's parts, with a space between two factors side by side ("m₂ ℓ₂²", not "m₂ℓ₂²"). */
function factors(nodes, kids) {
  const operand = (child) =>
    child && !(child.isToken && child.kind === "mo") && child.kind !== "mspace";
  const spaced = (i) => i && operand(nodes[i - 1]) && operand(nodes[i]);
  return kids.map((text, i) => (spaced(i) ? " " : "") + text).join("");
}

/** The text a reader should see for one formula, e.g. "θ̇₁² s₂ = (1/2) m₂ ℓ₂²". */
function formulaText(root) {
  return linear(root).replace(/\s+/g, " ").replace(/\(\s+/g, "(").replace(/\s+\)/g, ")").trim();
}

// ---- The pages. ----

/** Write `text` to `file` by way of a temporary file renamed over it: never half a file. */
function writeAtomically(file, text) {
  const temporary = path.join(path.dirname(file), `.${path.basename(file)}.part`);
  fs.writeFileSync(temporary, text, "utf8");
  fs.renameSync(temporary, file);
}

/** The formula's SVG as a file of its own: the size moves from the <svg> to the <img>. */
function svgFile(svg, outdir) {
  const size = {
    width: adaptor.getAttribute(svg, "width"),
    height: adaptor.getAttribute(svg, "height"),
    align: (adaptor.getAttribute(svg, "style") || "").match(/vertical-align:\s*([^;]+)/),
  };
  for (const name of ["width", "height", "style", "role", "focusable"]) {
    adaptor.removeAttribute(svg, name);
  }
  // MathJax numbers the glyph ids of each formula (MJX-12-TEX-I-1D703); in a file of its own
  // the number is not needed, and without it a formula the book shows twice is one file
  const text = adaptor.outerHTML(svg).replace(/MJX-\d+-/g, "MJX-");
  const name = crypto.createHash("sha1").update(text).digest("hex").slice(0, 16) + ".svg";
  const file = path.join(outdir, FOLDER, name);
  if (!fs.existsSync(file)) writeAtomically(file, '<?xml version="1.0" encoding="UTF-8"?>\n' + text);
  const style = `width: ${size.width}; height: ${size.height}` +
    (size.align ? `; vertical-align: ${size.align[1].trim()}` : "");
  return { file, style };
}

function typesetPage(file, outdir, config) {
  const source = fs.readFileSync(file, "utf8");
  const doctype = (source.match(/^\s*<!DOCTYPE[^>]*>/i) || ["<!DOCTYPE html>"])[0].trim();
  const tex = new TeX({ ...config.tex, packages: PACKAGES });
  const svg = new SVG({ ...config.svg, fontCache: "local" });
  const html = mathjax.document(source, { ...config.options, InputJax: tex, OutputJax: svg });
  html.findMath().compile().getMetrics().typeset().updateDocument();
  const found = Array.from(html.math);
  const errors = [];
  for (const item of found) {
    const box = item.typesetRoot;
    const image = adaptor.firstChild(box);
    const markup = adaptor.outerHTML(image);
    for (const error of markup.matchAll(/data-mjx-error="([^"]*)"/g)) {
      errors.push(`${error[1]} in ${item.math.slice(0, 80)}`);
    }
    const { file: svgPath, style } = svgFile(image, outdir);
    const src = path.relative(path.dirname(file), svgPath).split(path.sep).join("/");
    adaptor.remove(image);
    // "dark-light": the theme leaves such an image alone in the dark (typeset.css inverts it)
    const alt = formulaText(item.root);
    adaptor.append(box, adaptor.node("img", {
      class: "c3-math dark-light", src, alt, loading: "lazy", style }));
  }
  // A page with a TeX error is left as it was, raw TeX and all: the next build reports it
  // again, where a page written with an error box in it would pass unnoticed from then on.
  if (found.length && !errors.length) {
    // updateDocument() put MathJax's SVG stylesheet in the head; the page has no SVG of
    // its own now, and the little the containers need is in chain3dof-math.css
    for (const node of adaptor.childNodes(adaptor.head(html.document))) {
      if (adaptor.kind(node) === "style" && adaptor.getAttribute(node, "id") === "MJX-SVG-styles") {
        adaptor.remove(node);
      }
    }
    writeAtomically(file, doctype + "\n" + adaptor.outerHTML(adaptor.root(html.document)) + "\n");
  }
  return { math: found.length, errors };
}

function main() {
  const [outdir, ...pages] = process.argv.slice(2);
  const config = JSON.parse(fs.readFileSync(0, "utf8") || "{}");
  fs.mkdirSync(path.join(outdir, FOLDER), { recursive: true });
  const report = {};
  for (const page of pages) {
    report[path.relative(outdir, page)] = typesetPage(page, outdir, config);
  }
  process.stdout.write(JSON.stringify(report) + "\n");
}

main();
