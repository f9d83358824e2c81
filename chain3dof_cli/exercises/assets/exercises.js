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
    // BigNumber literals keep an integer's every digit, as Python's parser does
    var m = math.create(math.all, { number: "BigNumber", precision: 64 });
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
    m.config({ number: "BigNumber", precision: 64 });  // import resets the parser's numbers
    parse = keep;
    return parse;
  }

  function Refusal(message) { this.message = message; }

  function say(data, key, values) {
    return data.messages[key].replace(/\{(\w+)\}/g, function (all, name) {
      return values && name in values ? String(values[name]) : all;
    });
  }

  function num(node) { return Number(node.value); }

  /* The same first checks as the Python parser (chain3dof_cli/exercises/parsing.py). */
  /* sin^2(theta2), the textbook's notation: say how to write it (as Python's parser does). */
  function refuseFunctionPower(text, data) {
    var found = /\b(sin|cos|tan|sqrt)\s*(?:\^|\*\*)\s*(\d+)\s*\(/.exec(text);
    if (!found) return;
    var start = found.index + found[0].length - 1, depth = 0, end = start;
    for (; end < text.length; end++) {
      if (text[end] === "(") depth++;
      else if (text[end] === ")") depth--;
      if (depth === 0) break;
    }
    var arg = depth === 0 ? text.slice(start + 1, end).trim().replace(/\*\*/g, "^") : "...";
    throw new Refusal(say(data, "function_power", { fn: found[1], n: found[2], arg: arg }));
  }

  function prepare(text, data) {
    var limits = data.limits;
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
    refuseFunctionPower(text, data);
    if (/[;="'`\\]|\?|:|\bfunction\b|=>/.test(text)) {
      throw new Refusal("only numbers, names, + - * / ^ and brackets may appear in an answer");
    }
    var long = /(^|[^\w.])(\d{21,})(?![\w.])/.exec(text);
    if (long) throw new Refusal("the number " + long[2].slice(0, 12) + "... is too long");
    return text.replace(/\*\*/g, "^").replace(/\u00b7/g, "*").replace(/\u2212/g, "-");
  }

  function literalNumber(node) {
    if (node.type === "ParenthesisNode") return literalNumber(node.content);
    if (node.type === "ConstantNode") return num(node);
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
          if (!n.value || !n.value.isBigNumber) {
            throw new Refusal("only numbers and names may appear in the answer");
          }
          if (!isFinite(num(n))) throw new Refusal("numbers must be finite");
          return;
        case "SymbolNode":
          if (n.name === "pi") return;
          if (data.functions.indexOf(n.name) >= 0) {
            throw new Refusal(n.name + " is a function: write " + n.name + "(...)");
          }
          if (!Object.prototype.hasOwnProperty.call(names, n.name)) {
            var known = (data.vocabulary || []).indexOf(n.name) >= 0;
            throw new Refusal(say(data, known ? "not_here" : "unknown",
              { name: n.name, names: listing(data) }));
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
            throw new Refusal(say(data, "implicit"));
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

  /* The names to offer, as Python's parser lists them: canonical names and shorthands. */
  function listing(data) {
    var typed = data.canonical || {};
    var shown = Object.keys(typed).filter(function (n) { return typed[n] === n; });
    return shown.length ? shown.sort().join(", ") : "numbers only";
  }

  /* A text the parser could not read: two factors side by side, or a syntax slip. */
  function unreadable(text, data) {
    return new Refusal(say(data, /[\w.)]\s+[\w(]/.test(text) ? "implicit" : "syntax"));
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
      case "ConstantNode": return num(n);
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

  /* ---- The exact decision (as chain3dof_cli/exercises/exact.py): BigInt fractions. ---- */

  function Undecided(message) { this.message = message; }
  function Undefined() {}

  function gcd(a, b) {
    if (a < 0n) a = -a;
    if (b < 0n) b = -b;
    while (b) { var t = a % b; a = b; b = t; }
    return a;
  }

  function frac(n, d) {
    if (d === undefined) d = 1n;
    if (d === 0n) throw new Undefined();
    if (d < 0n) { n = -n; d = -d; }
    var g = gcd(n, d);
    return g > 1n ? { n: n / g, d: d / g } : { n: n, d: d };
  }

  function parseFrac(text) {
    var parts = String(text).split("/");
    return frac(BigInt(parts[0]), BigInt(parts[1] || "1"));
  }

  /* A typed decimal as Python reads it: an integer exactly, any other number as the double
   * it denotes, written in its shortest form (Python's repr, JavaScript's String). */
  function literalFrac(node) {
    if (node.value.isInteger()) return frac(BigInt(node.value.toFixed()));
    var m = /^(-?)(\d+)(?:\.(\d+))?(?:e([+-]?\d+))?$/.exec(String(num(node)));
    var digits = m[2] + (m[3] || ""), exponent = Number(m[4] || 0) - (m[3] || "").length;
    var n = BigInt(m[1] + digits);
    return exponent >= 0 ? frac(n * 10n ** BigInt(exponent)) : frac(n, 10n ** BigInt(-exponent));
  }

  function bits(x) {
    var a = x.n < 0n ? -x.n : x.n;
    return Math.max(a.toString(2).length, x.d.toString(2).length);
  }

  function bounded(x, exact, data) {
    if (bits(x) > exact.bits) throw new Undecided(say(data, "too_big", { bits: exact.bits }));
    return x;
  }

  function fadd(a, b) { return frac(a.n * b.d + b.n * a.d, a.d * b.d); }
  function fneg(a) { return { n: -a.n, d: a.d }; }
  function fmul(a, b) { return frac(a.n * b.n, a.d * b.d); }
  function fdiv(a, b) { if (b.n === 0n) throw new Undefined(); return frac(a.n * b.d, a.d * b.n); }
  function feq(a, b) { return a.n === b.n && a.d === b.d; }

  function integerRoot(n, k) {
    if (n < 2n) return n;
    var guess = 1n << BigInt(Math.ceil(n.toString(2).length / k));
    for (;;) {
      var better = (BigInt(k - 1) * guess + n / guess ** BigInt(k - 1)) / BigInt(k);
      if (better >= guess) return guess;
      guess = better;
    }
  }

  function fpow(base, e, exact, data) {
    if (e.d === 1n) {
      var n = e.n < 0n ? -e.n : e.n;
      if (base.n === 0n && e.n < 0n) throw new Undefined();
      if (bits(base) * Number(n) > exact.bits) {
        throw new Undecided(say(data, "too_big", { bits: exact.bits }));
      }
      var r = { n: base.n ** n, d: base.d ** n };
      return e.n < 0n ? fdiv(frac(1n), r) : r;
    }
    if (base.n < 0n) throw new Undefined();
    var k = Number(e.d);
    if (k > exact.root) throw new Undecided(say(data, "irrational_root"));
    var top = integerRoot(base.n, k), bottom = integerRoot(base.d, k);
    if (top ** e.d !== base.n || bottom ** e.d !== base.d) {
      throw new Undecided(say(data, "irrational_root"));
    }
    return fpow({ n: top, d: bottom }, frac(e.n), exact, data);
  }

  function isAngle(name) { return /^theta\d+$/.test(name); }

  /* The argument of a sine as {angle | "pi" | "": coefficient}. */
  function linearForm(n, data) {
    var odd = function () { return new Undecided(say(data, "odd_sine")); };
    if (n.type === "ParenthesisNode") return linearForm(n.content, data);
    if (n.type === "ConstantNode") return { "": literalFrac(n) };
    if (n.type === "SymbolNode") {
      var c = n.name === "pi" ? "pi" : data.canonical[n.name];
      if (c === "pi" || isAngle(c)) { var one = {}; one[c] = frac(1n); return one; }
      throw odd();
    }
    if (n.type !== "OperatorNode") throw odd();
    if (n.args.length === 1) {
      var inner = linearForm(n.args[0], data);
      if (n.fn === "unaryPlus") return inner;
      Object.keys(inner).forEach(function (k) { inner[k] = fneg(inner[k]); });
      return inner;
    }
    var left = linearForm(n.args[0], data), right = linearForm(n.args[1], data);
    var constant = function (f) { return Object.keys(f).every(function (k) { return k === ""; }); };
    var scaled = function (f, by) {
      var out = {};
      Object.keys(f).forEach(function (k) { out[k] = fmul(f[k], by); });
      return out;
    };
    if (n.fn === "add" || n.fn === "subtract") {
      var out = {};
      Object.keys(left).forEach(function (k) { out[k] = left[k]; });
      Object.keys(right).forEach(function (k) {
        var r = n.fn === "add" ? right[k] : fneg(right[k]);
        out[k] = out[k] ? fadd(out[k], r) : r;
      });
      return out;
    }
    if (n.fn === "divide") {
      if (!constant(right) || !right[""] || right[""].n === 0n) throw odd();
      return scaled(left, fdiv(frac(1n), right[""]));
    }
    if (n.fn === "multiply") {
      if (constant(left)) return scaled(right, left[""] || frac(0n));
      if (constant(right)) return scaled(left, right[""] || frac(0n));
    }
    throw odd();
  }

  function ctimes(a, b, exact, data) {
    return [bounded(fadd(fmul(a[0], b[0]), fneg(fmul(a[1], b[1]))), exact, data),
      bounded(fadd(fmul(a[0], b[1]), fmul(a[1], b[0])), exact, data)];
  }

  /* (cos, sin) of an argument: each angle's exact turn raised to its multiple. */
  function turn(argument, point, exact, data) {
    var form = linearForm(argument, data);
    Object.keys(form).forEach(function (k) { if (form[k].n === 0n) delete form[k]; });
    if (form[""]) throw new Undecided(say(data, "odd_sine"));
    var quarters = form.pi ? fmul(form.pi, frac(2n)) : frac(0n);
    delete form.pi;
    if (quarters.d !== 1n) throw new Undecided(say(data, "odd_sine"));
    var q = Number(((quarters.n % 4n) + 4n) % 4n);
    var result = [[frac(1n), frac(0n)], [frac(0n), frac(1n)], [frac(-1n), frac(0n)],
      [frac(0n), frac(-1n)]][q];
    Object.keys(form).sort().forEach(function (angle) {
      var m = form[angle];
      if (m.d !== 1n || (m.n < 0n ? -m.n : m.n) > BigInt(exact.multiple)) {
        throw new Undecided(say(data, "odd_sine"));
      }
      var t = point.turns[angle];
      var step = [t[0], m.n > 0n ? t[1] : fneg(t[1])];
      for (var i = 0n; i < (m.n < 0n ? -m.n : m.n); i++) result = ctimes(result, step, exact, data);
    });
    return result;
  }

  function fvalue(n, point, exact, data) {
    switch (n.type) {
      case "ParenthesisNode": return fvalue(n.content, point, exact, data);
      case "ConstantNode": return literalFrac(n);
      case "SymbolNode": {
        if (n.name === "pi") return point.values.pi;
        var c = data.canonical[n.name];
        if (data.shorthands[c]) {
          var sh = data.shorthands[c], arg = { type: "SymbolNode", name: sh[1][0] };
          for (var k = 1; k < sh[1].length; k++) {
            arg = { type: "OperatorNode", fn: "add", args: [arg, { type: "SymbolNode", name: sh[1][k] }] };
          }
          var cs = turn(arg, point, exact, data);
          return sh[0] === "sin" ? cs[1] : cs[0];
        }
        if (!(c in point.values)) throw new Undecided(say(data, "unknown_name", { name: n.name }));
        return point.values[c];
      }
      case "FunctionNode": {
        if (n.fn.name === "sqrt") {
          return fpow(fvalue(n.args[0], point, exact, data), frac(1n, 2n), exact, data);
        }
        var t = turn(n.args[0], point, exact, data);
        if (n.fn.name === "sin") return t[1];
        if (n.fn.name === "cos") return t[0];
        if (t[0].n === 0n) throw new Undefined();
        return bounded(fdiv(t[1], t[0]), exact, data);
      }
      default: {
        if (n.args.length === 1) {
          var inner = fvalue(n.args[0], point, exact, data);
          return n.fn === "unaryMinus" ? fneg(inner) : inner;
        }
        var a = fvalue(n.args[0], point, exact, data);
        if (n.fn === "pow") return fpow(a, fvalue(n.args[1], point, exact, data), exact, data);
        var b = fvalue(n.args[1], point, exact, data);
        var r = n.fn === "add" ? fadd(a, b) : n.fn === "subtract" ? fadd(a, fneg(b)) :
          n.fn === "multiply" ? fmul(a, b) : fdiv(a, b);
        return bounded(r, exact, data);
      }
    }
  }

  /* {status: correct|wrong|undecided, reason, ratio} for one component (index i). */
  function decide(tree, i, data) {
    var exact = data.exact, pairs = [], undefinedCount = 0;
    try {
      exact.points.forEach(function (raw, p) {
        var point = { values: {}, turns: {} };
        Object.keys(raw.values).forEach(function (k) { point.values[k] = parseFrac(raw.values[k]); });
        Object.keys(raw.turns).forEach(function (k) {
          point.turns[k] = raw.turns[k].map(parseFrac);
        });
        try { pairs.push([fvalue(tree, point, exact, data), parseFrac(exact.expected[i][p])]); }
        catch (error) { if (error instanceof Undefined) undefinedCount++; else throw error; }
      });
    } catch (error) {
      if (error instanceof Undecided) return { status: "undecided", reason: error.message };
      throw error;
    }
    var differ = pairs.some(function (p) { return !feq(p[0], p[1]); });
    if (pairs.length && !differ && pairs.length >= exact.points.length) return { status: "correct" };
    if (differ) {
      var ratio = null, same = true;
      pairs.forEach(function (p) {
        var r = p[1].n === 0n ? null : fdiv(p[0], p[1]);
        if (ratio === null && same) ratio = r;
        if (r === null || !ratio || !feq(r, ratio)) same = false;
      });
      return { status: "wrong", ratio: same ? ratio : null };
    }
    if (undefinedCount) return { status: "wrong", reason: say(data, "undefined") };
    return { status: "undecided", reason: say(data, "no_points") };
  }

  function readTree(text, data) {
    var prepared = prepare(text, data);
    var tree;
    try {
      tree = hardenedParse()(prepared);
    } catch (error) {
      if (error instanceof Refusal) throw error;
      throw unreadable(prepared, data);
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

  function ratioMessage(ratio, data) {
    if (!ratio) return say(data, "not_equal");
    if (ratio.n === -1n && ratio.d === 1n) return say(data, "sign");
    var top = ratio.n < 0n ? -ratio.n : ratio.n;
    if (ratio.d <= 48n && top <= 48n * 48n) {
      return say(data, "ratio", { ratio: ratio.d === 1n ? String(ratio.n) : ratio.n + "/" + ratio.d });
    }
    return say(data, "multiple");
  }

  function diagnosis(verdict, used, depends, data) {
    var missing = depends.filter(function (n) { return !used[n]; });
    if (missing.length) return say(data, "missing", { names: missing.join(", ") });
    var extra = Object.keys(used).filter(function (n) { return depends.indexOf(n) < 0; }).sort();
    if (extra.length) return say(data, "extra", { names: extra.join(", ") });
    return ratioMessage(verdict.ratio, data);
  }

  function hasDecimals(tree) {
    var found = false;
    tree.traverse(function (n) {
      if (n.type === "ConstantNode" && n.value && n.value.isBigNumber && !n.value.isInteger()) {
        found = true;
      }
    });
    return found;
  }

  function components(data, key, numbers) {
    return say(data, key, { s: numbers.length > 1 ? "s" : "", list: numbers.join(", ") });
  }

  function checkExpression(text, data) {
    var names = typedNames(data);
    var tree = readTree(text, data);
    var parts;
    if (data.kind === "vector") {
      var items = tree.type === "ArrayNode" ? tree.items : null;
      if (!items) throw new Refusal(say(data, "count", { count: data.expected.length }));
      if (items.length !== data.expected.length) {
        throw new Refusal(say(data, "count_not", { count: data.expected.length,
          given: items.length }));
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
    var verdicts = parts.map(function (p, i) { return decide(p, i, data); });
    /* settled: an undecided component whose values already disagree is wrong */
    var statuses = verdicts.map(function (v, i) {
      return v.status === "undecided" && !agree(mine[i], data.expected[i], data.agreement) ?
        "wrong" : v.status;
    });
    if (statuses.every(function (st) { return st === "correct"; })) return { status: "correct" };
    function matches(expected) {
      return expected.every(function (values, i) { return agree(mine[i], values, data.agreement); });
    }
    function known() {
      for (var k = 0; k < data.mistakes.length; k++) {
        if (matches(data.mistakes[k].values)) {
          return { status: "wrong", feedback: data.mistakes[k].feedback, known: true };
        }
      }
      return null;
    }
    if (data.kind === "vector") {
      var bad = [];
      statuses.forEach(function (st, i) { if (st === "wrong") bad.push(i + 1); });
      if (!bad.length) {
        var first = verdicts.filter(function (v) { return v.status === "undecided"; })[0];
        return { status: "undecided", feedback: "(" + first.reason + ")" };
      }
      return known() || { status: "wrong", feedback: components(data, "components", bad) };
    }
    if (statuses[0] === "undecided") {
      return { status: "undecided", feedback: "(" + verdicts[0].reason + ")" };
    }
    if (agree(mine[0], data.expected[0], data.agreement)) {
      return { status: "wrong", feedback: say(data, hasDecimals(tree) ? "decimals" : "near") };
    }
    return known() || { status: "wrong", feedback: diagnosis(verdicts[0], usedNames(tree, data),
      data.depends, data) };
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
    var prepared = prepare(text, data);
    var split = splitUnit(prepared, data);
    var body = split.body.trim();
    if (count) {
      body = body.replace(/^\(([\s\S]*)\)$/, "$1");
      if (body[0] !== "[") body = "[" + body + "]";
    }
    var tree;
    /* a trailing word that is no unit of this answer is named as such (as Python does) */
    function unitRefusal(otherwise) {
      var word = /[\d.)\]\s]\s*([A-Za-z][A-Za-z0-9*\/^.\s-]*)$/.exec(body);
      if (word && word[1].trim() !== "pi") {
        return new Refusal(data.unit ? say(data, "unit", { unit: word[1].trim(), wanted: data.unit })
          : say(data, "unit_none", { unit: word[1].trim() }));
      }
      return otherwise;
    }
    try {
      tree = hardenedParse()(body);
    } catch (error) {
      throw unitRefusal(unreadable(body, data));
    }
    if (!count && tree.type === "ArrayNode") throw new Refusal(say(data, "one_number"));
    var parts = count ? (tree.type === "ArrayNode" ? tree.items : null) : [tree];
    if (!parts) throw new Refusal(say(data, "count", { count: count }));
    if (count && parts.length !== count) {
      throw new Refusal(say(data, "count_not", { count: count, given: parts.length }));
    }
    return parts.map(function (p) {
      try { admit(p, {}, data); }
      catch (error) {
        if (error instanceof Refusal && error.message === say(data, "implicit")) {
          throw unitRefusal(error);
        }
        throw error;
      }
      var v = value(p, {});
      if (typeof v !== "number" || !isFinite(v)) throw new Refusal("the answer is not a real number");
      return v * split.factor;
    });
  }

  function within(v, target, data) {
    return Math.abs(v - target) <= Math.max(data.absolute, data.relative * Math.abs(target));
  }

  /* A number as Python's "%.6g" writes it. */
  function g6(v) {
    if (v === 0) return Object.is(v, -0) ? "-0" : "0";
    var parts = v.toExponential(5).split("e"), e = Number(parts[1]);
    var strip = function (t) { return t.indexOf(".") < 0 ? t : t.replace(/0+$/, "").replace(/\.$/, ""); };
    if (e < -4 || e >= 6) {
      return strip(parts[0]) + "e" + (e < 0 ? "-" : "+") + String(Math.abs(e)).padStart(2, "0");
    }
    return strip(v.toFixed(5 - e));
  }

  /* What was read, when it is not what was typed (a unit converted, arithmetic done). */
  function echo(text, values, data) {
    var split = splitUnit(prepare(text, data), data);
    var plainNumbers = /^[\s\[\](),]*([+-]?[\d.]+([eE][+-]?\d+)?[\s\[\](),]*)*$/;
    if (split.factor === 1 && plainNumbers.test(split.body)) return null;
    var shown = values.map(g6).join(", ");
    return say(data, "read", { value: values.length > 1 ? "[" + shown + "]" : shown,
      unit: data.unit, typed: String(text).trim() }).replace(/  /g, " ");
  }

  function checkNumbers(text, data) {
    var result = numberVerdict(text, data);
    var note = echo(text, result.values, data);
    delete result.values;
    if (note) result.note = note;
    return result;
  }

  function numberVerdict(text, data) {
    var vector = data.kind === "vector";
    var values = readNumbers(text, data, vector ? data.expected.length : 0);
    function verdict(status, feedback, known) {
      return { status: status, feedback: feedback, known: known, values: values };
    }
    var expected = vector ? data.expected : [data.expected];
    function matches(target) {
      var t = vector ? target : [target];
      return values.every(function (v, i) { return within(v, t[i], data); });
    }
    if (matches(data.expected)) return verdict("correct");
    for (var k = 0; k < data.mistakes.length; k++) {
      if (matches(data.mistakes[k].value)) {
        return verdict("wrong", data.mistakes[k].feedback, true);
      }
    }
    if (!vector) {
      var x = values[0], e = expected[0];
      if (within(-x, e, data)) return verdict("wrong", say(data, "sign"));
      if (within(x, e * Math.PI / 180, data) || within(x, e * 180 / Math.PI, data)) {
        return verdict("wrong", say(data, "degrees"));
      }
      if (within(x, 2 * e, data) || within(x, e / 2, data)) {
        return verdict("wrong", say(data, "factor2"));
      }
      return verdict("wrong", say(data, "tolerance"));
    }
    var bad = [];
    values.forEach(function (v, i) { if (!within(v, expected[i], data)) bad.push(i + 1); });
    return verdict("wrong", components(data, "components_tolerance", bad));
  }

  function checkChoice(key, data) {
    if (!key) throw new Refusal(say(data, "choose"));
    if (key === data.expected) return { status: "correct" };
    for (var k = 0; k < data.mistakes.length; k++) {
      if (data.mistakes[k].key === key) {
        return { status: "wrong", feedback: data.mistakes[k].feedback, known: true };
      }
    }
    return { status: "wrong", feedback: say(data, "not_that_one") };
  }

  /* The verdict on one answer: {status: correct|wrong|invalid|undecided, feedback}. */
  function check(text, data) {
    try {
      if (data.kind === "choice") return checkChoice(text, data);
      if (data.symbolic) return checkExpression(text, data);
      return checkNumbers(text, data);
    } catch (error) {
      if (error instanceof Refusal) return { status: "invalid", feedback: error.message };
      return { status: "invalid", feedback: say(data, "syntax") };
    }
  }

  /* ---- Preview: how a typed answer is read, shown as it is typed. ---- */

  /* A canonical name as the book writes it: theta2 -> \theta_{2}, thetadot1 -> \dot\theta_{1},
     l2 -> \ell_{2}, s23 -> s_{23}. */
  function nameTex(name, data) {
    var canonical = (data.canonical || {})[name] || name;
    var m = /^(thetaddot|thetadot|theta|l|m|g|s|c|[A-Za-z]+?)(\d+)$/.exec(canonical);
    if (!m) return canonical === "pi" ? "\\pi" : "\\mathrm{" + canonical + "}";
    var base = { thetaddot: "\\ddot{\\theta}", thetadot: "\\dot{\\theta}", theta: "\\theta",
      l: "\\ell" }[m[1]] || m[1];
    return base + "_{" + m[2] + "}";
  }

  function toTex(tree, data) {
    return tree.toTex({ parenthesis: "keep", implicit: "show", handler: function (node) {
      if (node.type === "SymbolNode" && !node.name.match(/^(sin|cos|tan|sqrt)$/)) {
        return nameTex(node.name, data);
      }
    } });
  }

  /* {tex, text} of how the answer is read, or null when it cannot be read (no preview). */
  function preview(text, data) {
    if (data.kind === "choice" || !String(text).trim()) return null;
    try {
      if (data.symbolic) {
        var tree = readTree(text, data), names = typedNames(data);
        var parts = data.kind === "vector" ?
          (tree.type === "ArrayNode" && tree.items.length === data.expected.length ? tree.items : null)
          : [tree];
        if (!parts) return null;
        parts.forEach(function (p) { admit(p, names, data); });
        return { tex: toTex(tree, data), text: tree.toString() };
      }
      var count = data.kind === "vector" ? data.expected.length : 0;
      readNumbers(text, data, count);            // refuses what the check would refuse
      var prepared = prepare(text, data), split = splitUnit(prepared, data);
      var body = split.body.trim();
      if (count) {
        body = body.replace(/^\(([\s\S]*)\)$/, "$1");
        if (body[0] !== "[") body = "[" + body + "]";
      }
      var numbers = hardenedParse()(body);
      var unit = prepared.slice(split.body.length).replace(/^[\s*]+/, "").trim();
      var unitTex = unit ? "\\;\\mathrm{" + unit.replace(/[\s*·.]+/g, "\\,") + "}" : "";
      return { tex: toTex(numbers, data) + unitTex,
        text: numbers.toString() + (unit ? " " + unit : "") };
    } catch (error) {
      return null;
    }
  }

  function showPreview(box, data, text) {
    var out = box.querySelector(".c3-preview");
    if (!out) return;
    var read = preview(text, data);
    if (window.MathJax && window.MathJax.typesetClear) window.MathJax.typesetClear([out]);
    if (!read) {
      out.textContent = "";
      out.hidden = true;
      out.removeAttribute("data-tex");
      return;
    }
    out.hidden = false;
    out.setAttribute("data-tex", read.tex);
    if (window.MathJax && window.MathJax.typesetPromise) {
      out.innerHTML = "read as: \\(" + escapeHtml(read.tex) + "\\)";
      window.MathJax.typesetPromise([out]).catch(function () { out.textContent = "read as: " + read.text; });
    } else {
      out.textContent = "read as: " + read.text;   // no MathJax on this page: plain text
    }
  }

  /* ---- Progress: the best attempt of each exercise, kept in this browser. ---- */

  var RANK = { correct: 3, undecided: 2, wrong: 1 };

  function validRecord(r) {
    return r && typeof r === "object" && typeof r.answer === "string" &&
      Object.prototype.hasOwnProperty.call(RANK, r.status);
  }

  /* The saved state, every malformed part ignored (a corrupted store never throws). */
  function load() {
    var all;
    try { all = JSON.parse(window.localStorage.getItem(STORE) || "{}"); }
    catch (error) { return { answers: {}, name: "" }; }
    if (!all || typeof all !== "object" || Array.isArray(all)) all = {};
    var answers = {}, raw = all.answers && typeof all.answers === "object" ? all.answers : {};
    Object.keys(raw).forEach(function (id) {
      var entry = raw[id];
      if (entry && validRecord(entry.best)) {
        answers[id] = { best: entry.best, last: validRecord(entry.last) ? entry.last : entry.best };
      }
    });
    return { answers: answers, name: typeof all.name === "string" ? all.name : "" };
  }

  function store(state) {
    try { window.localStorage.setItem(STORE, JSON.stringify(state)); }
    catch (error) { /* private mode: progress is simply not kept */ }
  }

  /* Keep the last attempt, and the best one: a solved exercise stays solved. */
  function save(id, record) {
    var state = load(), entry = state.answers[id];
    var best = entry && RANK[entry.best.status] >= RANK[record.status] ? entry.best : record;
    state.answers[id] = { best: best, last: record };
    store(state);
  }

  /* The file `chain3dof grade` reads: {student, seed, answers: {id: best answer}}. */
  function answersFile() {
    var state = load(), answers = {};
    Object.keys(state.answers).sort().forEach(function (id) {
      answers[id] = state.answers[id].best.answer;
    });
    return { format: "chain3dof-answers", student: state.name || "", seed: null,
      answers: answers };
  }

  function download(root) {
    var nameBox = root.querySelector(".c3-name");
    if (nameBox) {
      var state = load();
      state.name = nameBox.value.trim();
      store(state);
    }
    var data = answersFile();
    var blob = new Blob([JSON.stringify(data, null, 2) + "\n"], { type: "application/json" });
    var link = document.createElement("a");
    var slug = (data.student || "my").replace(/[^\w.-]+/g, "-").slice(0, 60);
    link.href = URL.createObjectURL(blob);
    link.download = "answers-" + slug + ".json";
    document.body.appendChild(link);
    link.click();
    setTimeout(function () { URL.revokeObjectURL(link.href); link.remove(); }, 0);
  }

  function typeset(el) {
    if (window.MathJax && window.MathJax.typesetPromise) window.MathJax.typesetPromise([el]);
  }

  var MARK = { correct: "✓", wrong: "✗", undecided: "~" };

  function show(box, data, result) {
    var out = box.querySelector(".c3-feedback");
    var mark = box.querySelector(".c3-status");
    out.className = "c3-feedback c3-" + result.status;
    var html;
    var note = result.note ? "<br>" + escapeHtml(result.note) : "";
    if (result.status === "correct") html = data.messages.correct + note;
    else if (result.status === "wrong") {
      html = data.messages.wrong + " " + result.feedback + note;
      if (!result.known && data.hints.length) {
        html += data.hints.map(function (h) { return "<br><em>hint:</em> " + h; }).join("");
      }
    } else {
      html = data.messages[result.status] + " " + escapeHtml(result.feedback);
    }
    out.innerHTML = html;
    var saved = load().answers[data.id];
    mark.textContent = saved ? MARK[saved.best.status] : (MARK[result.status] || "");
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
    var boxes = root.querySelectorAll(".c3-exercise"), done = 0, saved = load().answers;
    boxes.forEach(function (b) {
      var r = saved[b.getAttribute("data-exercise")];
      if (r && r.best.status === "correct") done++;
    });
    line.textContent = "Solved here: " + done + " of " + boxes.length +
      " (kept in this browser only).";
  }

  function initRoot(root) {
    if (root.getAttribute("data-ready")) return;
    root.setAttribute("data-ready", "1");
    var nameBox = root.querySelector(".c3-name"), button = root.querySelector(".c3-download");
    if (nameBox) nameBox.value = load().name;
    if (button) button.addEventListener("click", function () { download(root); });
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
    if (input) {
      input.addEventListener("input", function () { showPreview(box, data, input.value); });
    }
    form.addEventListener("submit", function (event) {
      event.preventDefault();
      var text = answer();
      var result = check(text, data);
      if (result.status !== "invalid") {
        save(data.id, { status: result.status, answer: text });
        offerSolution(box);
      }
      show(box, data, result);
      progress(root);
    });
    var saved = load().answers[data.id];
    if (saved) {
      if (input) { input.value = saved.last.answer; showPreview(box, data, input.value); }
      else {
        box.querySelectorAll("input[type=radio]").forEach(function (radio) {
          radio.checked = radio.value === saved.last.answer;
        });
      }
      box.querySelector(".c3-status").textContent = MARK[saved.best.status];
      offerSolution(box);
    }
    var reveal = box.querySelector(".c3-reveal");
    if (reveal) {
      reveal.addEventListener("click", function () {
        if (!load().answers[data.id]) return;         // only after an attempt
        var out = box.querySelector(".c3-solution");
        out.innerHTML = data.solution;                // built from the bank at build time
        out.hidden = false;
        reveal.hidden = true;
        typeset(out);
      });
    }
    progress(root);
  }

  /* After an attempt, the answer the bank allows to show (numbers, choices) may be asked for. */
  function offerSolution(box) {
    var reveal = box.querySelector(".c3-reveal");
    var out = box.querySelector(".c3-solution");
    if (reveal && out && out.hidden) reveal.hidden = false;
  }

  function initAll() {
    document.querySelectorAll(".c3-exercises").forEach(initRoot);
    document.querySelectorAll(".c3-exercise").forEach(init);
  }

  window.chain3dofExercises = { check: check, preview: preview, init: initAll, answersFile: answersFile };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", initAll);
  else initAll();
})();
