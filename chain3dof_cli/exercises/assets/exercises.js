/* chain3dof answer boxes: check an answer in the browser, with no kernel and no server.
 *
 * Each .c3-exercise carries JSON computed by chain3dof_cli.exercises.web at build time: for an
 * expression, the values of every name a student may type at sample points, the expected
 * values there and the values of each known mistake (never the expression itself).  The
 * student's text is parsed by a private, hardened math.js instance (see math.js's
 * "Expression security": import, createUnit, evaluate, parse ... disabled inside
 * expressions), the tree is checked against a whitelist (numbers, the allowed names,
 * + - * / ^, unary signs, sin cos tan sqrt; small literal exponents; bounded length, depth
 * and size), and evaluated by the small walker below — never by math.js's evaluate.
 * Progress is kept in localStorage.
 */
(function () {
  "use strict";

  var STORE = "chain3dof-exercises";
  var parse = null;

  function hardenedParse() {
    if (parse) return parse;
    if (typeof math === "undefined" || !math.create) {
      throw new Error("math.js did not load");
    }
    var m = math.create(math.all, { number: "number" });
    var keep = m.parse;
    function disabled(name) {
      return function () { throw new Error("Function " + name + " is disabled"); };
    }
    var off = {};
    ["import", "createUnit", "reviver", "evaluate", "parse", "compile", "simplify",
      "derivative", "resolve", "rationalize", "help", "chain"].forEach(function (name) {
      off[name] = disabled(name);
    });
    m.import(off, { override: true });
    parse = keep;
    return parse;
  }

  function Refusal(message) { this.message = message; }

  /* The same first checks as the Python parser (chain3dof_cli/exercises/parsing.py). */
  function prepare(text, limits) {
    text = String(text).trim();
    if (!text) throw new Refusal("the answer is empty");
    if (text.length > limits.length) {
      throw new Refusal("the answer is too long (" + text.length + " characters; at most " +
        limits.length + ")");
    }
    var depth = 0, deepest = 0;
    for (var i = 0; i < text.length; i++) {
      var c = text[i];
      if (c === "(" || c === "[" || c === "{") { depth++; deepest = Math.max(deepest, depth); }
      else if (c === ")" || c === "]" || c === "}") depth--;
    }
    if (deepest > limits.depth) {
      throw new Refusal("too many nested brackets (at most " + limits.depth + ")");
    }
    if (/[;="'`\\]|\?|:|\bfunction\b|=>/.test(text)) {
      throw new Refusal("only numbers, names, + - * / ^ and brackets may appear in an answer");
    }
    return text.replace(/\*\*/g, "^").replace(/\u00b7/g, "*").replace(/\u2212/g, "-");
  }

  function literalNumber(node) {
    if (node.type === "ParenthesisNode") return literalNumber(node.content);
    if (node.type === "ConstantNode" && typeof node.value === "number") return node.value;
    if (node.type === "OperatorNode" && node.args.length === 1 &&
        (node.fn === "unaryMinus" || node.fn === "unaryPlus")) {
      var inner = literalNumber(node.args[0]);
      return inner === null ? null : (node.fn === "unaryMinus" ? -inner : inner);
    }
    if (node.type === "OperatorNode" && node.fn === "divide" && !node.implicit) {
      var top = literalNumber(node.args[0]), bottom = literalNumber(node.args[1]);
      if (top !== null && bottom) return top / bottom;
    }
    return null;
  }

  var BINARY = { add: 1, subtract: 1, multiply: 1, divide: 1, pow: 1 };

  /* Walk the tree once: refuse anything outside the whitelist. */
  function admit(node, names, data) {
    var count = 0;
    function visit(n, depth) {
      if (++count > data.limits.nodes) {
        throw new Refusal("the answer is too long (more than " + data.limits.nodes +
          " terms and factors)");
      }
      if (depth > data.limits.depth) throw new Refusal("the answer is too deeply nested");
      switch (n.type) {
        case "ParenthesisNode": visit(n.content, depth + 1); return;
        case "ConstantNode":
          if (typeof n.value !== "number" || !isFinite(n.value)) {
            throw new Refusal("only numbers and names may appear in the answer");
          }
          return;
        case "SymbolNode":
          if (n.name === "pi") return;
          if (data.functions.indexOf(n.name) >= 0) {
            throw new Refusal(n.name + " is a function: write " + n.name + "(...)");
          }
          if (!Object.prototype.hasOwnProperty.call(names, n.name)) {
            throw new Refusal("unknown name '" + n.name + "'; use " + listing(names));
          }
          return;
        case "FunctionNode":
          if (!n.fn || n.fn.type !== "SymbolNode" || data.functions.indexOf(n.fn.name) < 0) {
            throw new Refusal("function calls other than " + data.functions.join(", ") +
              " are not allowed");
          }
          if (n.args.length !== 1) throw new Refusal(n.fn.name + " takes exactly one argument");
          visit(n.args[0], depth + 1);
          return;
        case "OperatorNode":
          if (n.implicit) {
            throw new Refusal("write * between factors (2*l2, not 2 l2)");
          }
          if (n.args.length === 1 && (n.fn === "unaryMinus" || n.fn === "unaryPlus")) {
            visit(n.args[0], depth + 1);
            return;
          }
          if (n.args.length === 2 && BINARY[n.fn]) {
            if (n.fn === "pow") {
              var e = literalNumber(n.args[1]);
              if (e === null) throw new Refusal("exponents must be plain numbers (like 2, -1 or 1/2)");
              if (Math.abs(e) > data.limits.exponent) {
                throw new Refusal("the exponent " + e + " is too large (at most " +
                  data.limits.exponent + ")");
              }
            }
            visit(n.args[0], depth + 1);
            visit(n.args[1], depth + 1);
            return;
          }
          throw new Refusal("only + - * / and powers (^ or **) are allowed");
        default:
          throw new Refusal(describe(n.type) + " are not allowed in an answer");
      }
    }
    visit(node, 0);
  }

  function describe(type) {
    return ({
      AccessorNode: "attribute access and subscripts", IndexNode: "subscripts",
      AssignmentNode: "assignments", FunctionAssignmentNode: "function definitions",
      ArrayNode: "lists of values", ObjectNode: "objects", RangeNode: "ranges",
      ConditionalNode: "conditional expressions", BlockNode: "several statements",
      RelationalNode: "comparisons"
    })[type] || type;
  }

  function listing(names) {
    var shown = Object.keys(names).filter(function (n) { return names[n]; });
    return shown.length ? shown.sort().join(", ") : "numbers only";
  }

  var FUNCTIONS = { sin: Math.sin, cos: Math.cos, tan: Math.tan, sqrt: Math.sqrt };
  var OPS = {
    add: function (a, b) { return a + b; }, subtract: function (a, b) { return a - b; },
    multiply: function (a, b) { return a * b; }, divide: function (a, b) { return a / b; },
    pow: function (a, b) { return Math.pow(a, b); }
  };

  function value(n, scope) {
    switch (n.type) {
      case "ParenthesisNode": return value(n.content, scope);
      case "ConstantNode": return n.value;
      case "SymbolNode": return n.name === "pi" ? Math.PI : scope[n.name];
      case "FunctionNode": return FUNCTIONS[n.fn.name](value(n.args[0], scope));
      default:
        if (n.args.length === 1) {
          var inner = value(n.args[0], scope);
          return n.fn === "unaryMinus" ? -inner : inner;
        }
        return OPS[n.fn](value(n.args[0], scope), value(n.args[1], scope));
    }
  }

  function readTree(text, data) {
    var prepared = prepare(text, data.limits);
    var tree;
    try {
      tree = hardenedParse()(prepared);
    } catch (error) {
      if (error instanceof Refusal) throw error;
      throw new Refusal("could not read the answer: check the brackets, and write * between " +
        "factors (2*l2, not 2 l2) and ** or ^ for powers");
    }
    return tree;
  }

  function typedNames(data) {
    var names = {};
    Object.keys(data.used || {}).forEach(function (n) { names[n] = true; });
    return names;
  }

  function agree(mine, theirs, agreement) {
    var scale = 0;
    theirs.forEach(function (v) { scale = Math.max(scale, Math.abs(v)); });
    for (var i = 0; i < theirs.length; i++) {
      var a = mine[i];
      if (typeof a !== "number" || a !== a || Math.abs(a - theirs[i]) > agreement * scale + 1e-12) {
        return false;
      }
    }
    return true;
  }

  function usedNames(tree, data) {
    var used = {};
    tree.traverse(function (n) {
      if (n.type === "SymbolNode" && data.used[n.name]) {
        data.used[n.name].forEach(function (c) { used[c] = true; });
      }
    });
    return used;
  }

  function diagnosis(mine, theirs, used, depends) {
    var missing = depends.filter(function (n) { return !used[n]; });
    if (missing.length) return "the answer depends on " + missing.join(", ") + "; yours does not";
    var extra = Object.keys(used).filter(function (n) { return depends.indexOf(n) < 0; }).sort();
    if (extra.length) return "the answer does not depend on " + extra.join(", ") + "; yours does";
    var ratios = [];
    for (var i = 0; i < theirs.length; i++) {
      if (Math.abs(theirs[i]) > 1e-12) ratios.push(mine[i] / theirs[i]);
    }
    if (ratios.length && ratios.every(function (r) { return r === r; })) {
      var lo = Math.min.apply(null, ratios), hi = Math.max.apply(null, ratios);
      if (hi - lo <= 1e-7 * Math.max(1, Math.abs(ratios[0]))) {
        if (Math.abs(ratios[0] + 1) < 1e-7) return "the sign is wrong";
        return "your answer is a constant multiple of the right one: check the constant factor";
      }
    }
    return "your answer is not equal to the expected one";
  }

  function checkExpression(text, data) {
    var names = typedNames(data);
    var tree = readTree(text, data);
    var parts;
    if (data.kind === "vector") {
      var items = tree.type === "ArrayNode" ? tree.items : null;
      if (!items) throw new Refusal("give " + data.expected.length + " components, like [a, b, c]");
      if (items.length !== data.expected.length) {
        throw new Refusal("give " + data.expected.length + " components, not " + items.length);
      }
      parts = items;
    } else {
      parts = [tree];
    }
    parts.forEach(function (p) { admit(p, names, data); });
    var mine = parts.map(function (p) {
      return data.scope.map(function (point) {
        var v = value(p, point);
        return typeof v === "number" && isFinite(v) ? v : NaN;
      });
    });
    function matches(expected) {
      return expected.every(function (values, i) { return agree(mine[i], values, data.agreement); });
    }
    if (matches(data.expected)) return { status: "correct" };
    for (var k = 0; k < data.mistakes.length; k++) {
      if (matches(data.mistakes[k].values)) {
        return { status: "wrong", feedback: data.mistakes[k].feedback, known: true };
      }
    }
    if (data.kind === "vector") {
      var bad = [];
      data.expected.forEach(function (values, i) {
        if (!agree(mine[i], values, data.agreement)) bad.push(i + 1);
      });
      return { status: "wrong", feedback: "component" + (bad.length > 1 ? "s " : " ") +
        bad.join(", ") + " not equal to the expected one" };
    }
    var used = usedNames(tree, data);
    return { status: "wrong", feedback: diagnosis(mine[0], data.expected[0], used, data.depends) };
  }

  function spelling(text) { return text.replace(/[\s*.\u00b7]/g, ""); }

  function splitUnit(text, data) {
    for (var i = 1; i < text.length; i++) {
      if (/[A-Za-z]/.test(text[i]) && text.slice(0, i).trim() &&
          Object.prototype.hasOwnProperty.call(data.units, spelling(text.slice(i)))) {
        return { body: text.slice(0, i).replace(/[\s*]+$/, ""), factor: data.units[spelling(text.slice(i))] };
      }
    }
    return { body: text, factor: 1 };
  }

  function readNumbers(text, data, count) {
    var prepared = prepare(text, data.limits);
    var split = splitUnit(prepared, data);
    var body = split.body.trim();
    if (count) {
      body = body.replace(/^\(([\s\S]*)\)$/, "$1");
      if (body[0] !== "[") body = "[" + body + "]";
    }
    var tree;
    try {
      tree = hardenedParse()(body);
    } catch (error) {
      var word = /[\d.)\]\s]\s*([A-Za-z][A-Za-z0-9*\/^.\s-]*)$/.exec(body);
      if (word && word[1].trim() !== "pi") {
        throw new Refusal("the unit '" + word[1].trim() + "' is not one for this answer; " +
          (data.unit ? "give it in " + data.unit + " or as a plain number" : "drop it"));
      }
      throw new Refusal("could not read the answer: check the brackets, and write * between " +
        "factors and ** or ^ for powers");
    }
    var parts = count ? (tree.type === "ArrayNode" ? tree.items : null) : [tree];
    if (!parts) throw new Refusal("give " + count + " components, like [a, b, c]");
    if (count && parts.length !== count) {
      throw new Refusal("give " + count + " components, not " + parts.length);
    }
    return parts.map(function (p) {
      admit(p, {}, data);
      var v = value(p, {});
      if (typeof v !== "number" || !isFinite(v)) throw new Refusal("the answer is not a real number");
      return v * split.factor;
    });
  }

  function within(v, target, data) {
    return Math.abs(v - target) <= Math.max(data.absolute, data.relative * Math.abs(target));
  }

  function checkNumbers(text, data) {
    var vector = data.kind === "vector";
    var values = readNumbers(text, data, vector ? data.expected.length : 0);
    var expected = vector ? data.expected : [data.expected];
    function matches(target) {
      var t = vector ? target : [target];
      return values.every(function (v, i) { return within(v, t[i], data); });
    }
    if (matches(data.expected)) return { status: "correct" };
    for (var k = 0; k < data.mistakes.length; k++) {
      if (matches(data.mistakes[k].value)) {
        return { status: "wrong", feedback: data.mistakes[k].feedback, known: true };
      }
    }
    if (!vector) {
      var x = values[0], e = expected[0];
      if (within(-x, e, data)) return { status: "wrong", feedback: "the sign is wrong" };
      if (within(x, e * Math.PI / 180, data) || within(x, e * 180 / Math.PI, data)) {
        return { status: "wrong", feedback: "degrees and radians mixed up?" };
      }
      if (within(x, 2 * e, data) || within(x, e / 2, data)) {
        return { status: "wrong", feedback: "off by a factor 2" };
      }
      return { status: "wrong", feedback: "not within the tolerance of the expected value" };
    }
    var bad = [];
    values.forEach(function (v, i) { if (!within(v, expected[i], data)) bad.push(i + 1); });
    return { status: "wrong", feedback: "component" + (bad.length > 1 ? "s " : " ") +
      bad.join(", ") + " not within the tolerance" };
  }

  function checkChoice(key, data) {
    if (!key) throw new Refusal("choose one of the options");
    if (key === data.expected) return { status: "correct" };
    for (var k = 0; k < data.mistakes.length; k++) {
      if (data.mistakes[k].key === key) {
        return { status: "wrong", feedback: data.mistakes[k].feedback, known: true };
      }
    }
    return { status: "wrong", feedback: "not that one" };
  }

  /* The verdict on one answer: {status: correct|wrong|invalid, feedback}. */
  function check(text, data) {
    try {
      if (data.kind === "choice") return checkChoice(text, data);
      if (data.symbolic) return checkExpression(text, data);
      return checkNumbers(text, data);
    } catch (error) {
      if (error instanceof Refusal) return { status: "invalid", feedback: error.message };
      return { status: "invalid", feedback: "could not read the answer" };
    }
  }

  function load() {
    try { return JSON.parse(window.localStorage.getItem(STORE) || "{}") || {}; }
    catch (error) { return {}; }
  }

  function save(id, record) {
    try {
      var all = load();
      all[id] = record;
      window.localStorage.setItem(STORE, JSON.stringify(all));
    } catch (error) { /* private mode: progress is simply not kept */ }
  }

  function typeset(el) {
    if (window.MathJax && window.MathJax.typesetPromise) window.MathJax.typesetPromise([el]);
  }

  function show(box, data, result) {
    var out = box.querySelector(".c3-feedback");
    var mark = box.querySelector(".c3-status");
    out.className = "c3-feedback c3-" + result.status;
    var html;
    if (result.status === "correct") html = "✓ correct";
    else if (result.status === "wrong") {
      html = "✗ " + result.feedback;
      if (!result.known && data.hints.length) {
        html += data.hints.map(function (h) { return "<br><em>hint:</em> " + h; }).join("");
      }
    } else {
      html = "⚠ could not read the answer: " + escapeHtml(result.feedback);
    }
    out.innerHTML = html;
    mark.textContent = result.status === "correct" ? "✓" : (result.status === "wrong" ? "✗" : "");
    typeset(out);
  }

  function escapeHtml(text) {
    return String(text).replace(/[&<>"]/g, function (c) {
      return { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" }[c];
    });
  }

  function progress(root) {
    var line = root.querySelector(".c3-progress");
    if (!line) return;
    var boxes = root.querySelectorAll(".c3-exercise"), done = 0, saved = load();
    boxes.forEach(function (b) {
      var r = saved[b.getAttribute("data-exercise")];
      if (r && r.status === "correct") done++;
    });
    line.textContent = "Solved here: " + done + " of " + boxes.length +
      " (kept in this browser only).";
  }

  function init(box) {
    if (box.getAttribute("data-ready")) return;
    box.setAttribute("data-ready", "1");
    var data = JSON.parse(box.querySelector(".c3-data").textContent);
    var form = box.querySelector(".c3-form");
    var input = box.querySelector(".c3-answer");
    var root = box.closest(".c3-exercises") || document;
    function answer() {
      if (input) return input.value;
      var picked = box.querySelector("input[type=radio]:checked");
      return picked ? picked.value : "";
    }
    form.addEventListener("submit", function (event) {
      event.preventDefault();
      var text = answer();
      var result = check(text, data);
      show(box, data, result);
      if (result.status !== "invalid") save(data.id, { status: result.status, answer: text });
      progress(root);
    });
    var saved = load()[data.id];
    if (saved) {
      if (input) input.value = saved.answer;
      else {
        var radio = box.querySelector("input[type=radio][value=\"" + saved.answer + "\"]");
        if (radio) radio.checked = true;
      }
      box.querySelector(".c3-status").textContent = saved.status === "correct" ? "✓" : "✗";
    }
    progress(root);
  }

  function initAll() {
    document.querySelectorAll(".c3-exercise").forEach(init);
  }

  window.chain3dofExercises = { check: check, init: initAll };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", initAll);
  else initAll();
})();
