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
    if (!text) throw new Refusal(say(data, "empty"));
    if (text.length > limits.length) {
      throw new Refusal(say(data, "too_long", { length: text.length, limit: limits.length }));
    }
    var depth = 0, deepest = 0;
    for (var i = 0; i < text.length; i++) {
      var c = text[i];
      if (c === "(" || c === "[" || c === "{") { depth++; deepest = Math.max(deepest, depth); }
      else if (c === ")" || c === "]" || c === "}") depth--;
    }
    if (deepest > limits.depth) throw new Refusal(say(data, "too_nested", { limit: limits.depth }));
    refuseFunctionPower(text, data);
    /* the same checks, in the same order and with the same patterns, as parsing.prepare */
    if (text.indexOf(";") >= 0) throw new Refusal(say(data, "semicolon"));
    if (new RegExp(data.patterns.forbidden).test(text)) throw new Refusal(say(data, "characters"));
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
      AccessorNode: "attribute access (a.b)", IndexNode: "subscripts (a[i])",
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

  /* parsing.refuse_decimal_comma: 0,5 where a list is not expected. */
  function refuseDecimalComma(text, data) {
    var found = new RegExp(data.patterns.decimal_comma).exec(text);
    if (found) {
      throw new Refusal(say(data, "decimal_comma", { typed: found[0], fixed: found[0].replace(",", ".") }));
    }
  }

  function readTree(text, data) {
    var prepared = prepare(text, data);
    if (data.kind !== "vector") refuseDecimalComma(prepared, data);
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
    } else {
      refuseDecimalComma(body, data);          // as quantities.read_number, in this order
      if (body.indexOf(",") >= 0) throw new Refusal(say(data, "one_number"));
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
    if (!parts) throw unitRefusal(new Refusal(say(data, "count", { count: count })));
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

  /* A number as Python's "%.{digits}g" writes it. */
  function gFormat(v, digits) {
    if (v === 0) return Object.is(v, -0) ? "-0" : "0";
    var parts = v.toExponential(digits - 1).split("e"), e = Number(parts[1]);
    var strip = function (t) { return t.indexOf(".") < 0 ? t : t.replace(/0+$/, "").replace(/\.$/, ""); };
    if (e < -4 || e >= digits) {
      return strip(parts[0]) + "e" + (e < 0 ? "-" : "+") + String(Math.abs(e)).padStart(2, "0");
    }
    return strip(v.toFixed(digits - 1 - e));
  }

  function g6(v) { return gFormat(v, 6); }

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

  /* ---- Per-student numbers: bank.py's draw, and the answers from the page kernel. ---- */

  /* SHA-256 (FIPS 180-4) of bytes, as 32 bytes: the digest bank.pick draws with. */
  var K256 = [
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2];

  function rotr(x, n) { return (x >>> n) | (x << (32 - n)); }

  function sha256(bytes) {
    var size = bytes.length, count = ((size + 9 + 63) >>> 6) * 16, words = [];
    for (var i = 0; i < count; i++) words.push(0);
    for (i = 0; i < size; i++) words[i >>> 2] |= bytes[i] << (24 - 8 * (i & 3));
    words[size >>> 2] |= 0x80 << (24 - 8 * (size & 3));
    words[count - 2] = Math.floor(size / 0x20000000);
    words[count - 1] = (size * 8) | 0;
    var h = [0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c,
      0x1f83d9ab, 0x5be0cd19], w = [];
    for (var block = 0; block < count; block += 16) {
      for (var t = 0; t < 64; t++) {
        if (t < 16) w[t] = words[block + t] | 0;
        else {
          var x = w[t - 15], y = w[t - 2];
          w[t] = (w[t - 16] + (rotr(x, 7) ^ rotr(x, 18) ^ (x >>> 3)) + w[t - 7] +
            (rotr(y, 17) ^ rotr(y, 19) ^ (y >>> 10))) | 0;
        }
      }
      var a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], k = h[7];
      for (t = 0; t < 64; t++) {
        var t1 = (k + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) +
          K256[t] + w[t]) | 0;
        var t2 = ((rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c))) | 0;
        k = g; g = f; f = e; e = (d + t1) | 0; d = c; c = b; b = a; a = (t1 + t2) | 0;
      }
      [a, b, c, d, e, f, g, k].forEach(function (v, j) { h[j] = (h[j] + v) | 0; });
    }
    var out = [];
    for (i = 0; i < 32; i++) out.push((h[i >>> 2] >>> (24 - 8 * (i & 3))) & 255);
    return out;
  }

  function sha256hex(text) {
    return sha256(new TextEncoder().encode(text)).map(function (b) {
      return (b < 16 ? "0" : "") + b.toString(16);
    }).join("");
  }

  /* bank.pick: the first 64 bits of SHA-256("id NUL seed NUL name"), modulo the count. */
  function pick(id, seed, name, count) {
    var digest = sha256(new TextEncoder().encode(id + "\u0000" + seed + "\u0000" + name));
    var x = 0n;
    for (var i = 0; i < 8; i++) x = (x << 8n) | BigInt(digest[i]);
    return Number(x % BigInt(count));
  }

  var STATE_NAMES = {};
  ["q", "qd", "qdd"].forEach(function (key) {
    [1, 2, 3].forEach(function (i) { STATE_NAMES[key + i] = [key, i - 1]; });
  });
  var RADIANS_PER_DEGREE = Math.PI / 180;   /* torques.RADIANS_PER_DEGREE */
  var BODY_MASS = { column: "m1", link2: "m2", link3: "m3", load2: "M2", load3: "M3" };

  /* bank.drawn for one seed: the drawn values, their text, the arm and state they make. */
  function drawVariant(p, id, seed) {
    var out = { values: {}, shown: Object.assign({}, p.shown), arm: Object.assign({}, p.arm),
      state: { q: p.state.q.slice(), qd: p.state.qd.slice(), qdd: p.state.qdd.slice() } };
    p.variants.forEach(function (v) {
      var k = pick(id, seed, v.name, v.values.length), place = STATE_NAMES[v.name];
      out.values[v.name] = v.values[k];
      out.shown[v.name] = v.shown[k];
      if (place) out.state[place[0]][place[1]] = v.values[k];
      else out.arm[v.name] = v.values[k];
    });
    return out;
  }

  function radians(list) { return list.map(function (v) { return v * RADIANS_PER_DEGREE; }); }

  /* sources.compute for the answers the kernel gives: a torque query, a dominant term or
     body, one body's kinetic energy (the arm with every other body's mass set to zero). */
  function kernelValue(spec, arm, state) {
    var kernel = window.chain3dof, scale = spec.scale === undefined ? 1 : Number(spec.scale);
    var q = radians(state.q), qd = radians(state.qd || [0, 0, 0]);
    if (spec.torques === undefined && spec.dominant === undefined) {
      var alone = Object.assign({}, arm);
      Object.keys(BODY_MASS).forEach(function (b) { if (b !== spec.body) alone[BODY_MASS[b]] = 0; });
      return kernel.energy(alone, q, qd).kinetic * scale;
    }
    var joints = kernel.torques(arm, q, qd, radians(state.qdd || [0, 0, 0])).joints;
    if (spec.dominant !== undefined) {
      var joint = joints[spec.joint - 1], names = spec.dominant === "terms" ? kernel.TERMS : kernel.BODIES;
      var of = function (n) { return Math.abs(spec.dominant === "terms" ? joint[n] : joint.bodies[n]); };
      return names.reduce(function (best, n) { return of(n) > of(best) ? n : best; }, names[0]);
    }
    var which = spec.torques;
    var values = joints.map(function (j) {
      return (which === "total" || kernel.TERMS.indexOf(which) >= 0 ? j[which] : j.bodies[which]) * scale;
    });
    return spec.joint === undefined ? values : values[spec.joint - 1];
  }

  /* mistakes.wrong_answer for the page's exercises. */
  function wrongValue(m, p, drawn, right) {
    if (m.option !== undefined) return m.option;
    if (m.answer || m.arm || m.state) {
      return kernelValue(Object.assign({}, p.answer, m.answer || {}),
        Object.assign({}, drawn.arm, m.arm || {}), Object.assign({}, drawn.state, m.state || {}));
    }
    var by = m.factor !== undefined ? Number(m.factor) : -1;   // else negate
    return Array.isArray(right) ? right.map(function (v) { return v * by; }) : right * by;
  }

  function fillIn(text, shown) {
    return text.replace(/\{\{\s*(\w+)\s*\}\}/g, function (all, name) {
      return name in shown ? escapeHtml(shown[name]) : all;
    });
  }

  /* The widget data of `seed`'s variant of a computable exercise, as web.widget_data writes
     it for instance(id, seed): its prompt, expected answer, mistakes, revealed value and
     worked solution (its numbers filled as the prompt's: solutions.solution_markdown). */
  function personalise(data, seed) {
    var p = data.personal;
    var drawn = drawVariant(p, data.id, seed);
    var right = kernelValue(p.answer, drawn.arm, drawn.state);
    var out = Object.assign({}, data, { seed: seed, values: drawn.values,
      prompt: fillIn(p.prompt, drawn.shown), expected: right });
    if (p.worked) out.worked = fillIn(p.worked, drawn.shown);   // the solution quotes your numbers
    out.mistakes = p.mistakes.map(function (m) {
      var wrong = wrongValue(m, p, drawn, right), feedback = fillIn(m.feedback, drawn.shown);
      return data.kind === "choice" ? { key: wrong, feedback: feedback } : { value: wrong, feedback: feedback };
    });
    out.solution = revealed(out);
    return out;
  }

  /* web.revealed: the value with its unit (to 4 significant digits), or the right option. */
  function revealed(data) {
    if (data.kind === "choice") {
      var option = data.options.filter(function (o) { return o.key === data.expected; })[0];
      return say(data, "reveal_option", { option: option ? option.html : "" });
    }
    var values = data.kind === "vector" ? data.expected : [data.expected];
    var shown = values.map(function (v) { return gFormat(v, 4); }).join(", ");
    if (data.kind === "vector") shown = "[" + shown + "]";
    return say(data, "reveal_value", { value: escapeHtml(shown + (data.unit ? " " + data.unit : "")) });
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
    if (canTypeset()) {
      out.innerHTML = "read as: \\(" + escapeHtml(read.tex) + "\\)";
      typeset(out).catch(function () { out.textContent = "read as: " + read.text; });
    } else {
      out.textContent = "read as: " + read.text;   // no MathJax on this page: plain text
    }
  }

  /* ---- Progress: the best attempt of each exercise, kept in this browser. ---- */

  var RANK = { correct: 3, undecided: 2, wrong: 1 };

  function validRecord(r) {
    return r && typeof r === "object" && typeof r.answer === "string" &&
      Object.prototype.hasOwnProperty.call(RANK, r.status) &&
      (r.seed === undefined || r.seed === null || typeof r.seed === "string");
  }

  /* The saved state, every malformed part ignored (a corrupted store never throws). */
  function load() {
    var all;
    try { all = JSON.parse(window.localStorage.getItem(STORE) || "{}"); }
    catch (error) { return { answers: {}, name: "", seed: "" }; }
    if (!all || typeof all !== "object" || Array.isArray(all)) all = {};
    var answers = {}, raw = all.answers && typeof all.answers === "object" ? all.answers : {};
    Object.keys(raw).forEach(function (id) {
      var entry = raw[id];
      if (entry && validRecord(entry.best)) {
        answers[id] = { best: entry.best, last: validRecord(entry.last) ? entry.last : entry.best };
      }
    });
    return { answers: answers, name: typeof all.name === "string" ? all.name : "",
      seed: typeof all.seed === "string" ? all.seed : "" };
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

  /* The file `chain3dof grade` reads: {student, seed, answers: {id: best answer}, seeds:
     {id: the seed that answer was given under, null for the book's numbers}}. */
  function answersFile() {
    var state = load(), answers = {}, seeds = {};
    Object.keys(state.answers).sort().forEach(function (id) {
      answers[id] = state.answers[id].best.answer;
      seeds[id] = state.answers[id].best.seed || null;
    });
    return { format: "chain3dof-answers", student: state.name || "", seed: state.seed || null,
      answers: answers, seeds: seeds };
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

  /* Typeset an element: the book's own helper (window.chain3dofTypeset) where the page
     has it, else MathJax's, else nothing (the TeX stays as text). A promise either way:
     true when the element was typeset. */
  function typeset(el) {
    var run = null;
    if (typeof window.chain3dofTypeset === "function") run = function () { return window.chain3dofTypeset(el); };
    else if (window.MathJax && window.MathJax.typesetPromise) {
      if (window.MathJax.typesetClear) window.MathJax.typesetClear([el]);
      run = function () { return window.MathJax.typesetPromise([el]); };
    }
    if (!run) return Promise.resolve(false);
    try { return Promise.resolve(run()).then(function () { return true; }); }
    catch (error) { return Promise.reject(error); }
  }

  function canTypeset() {
    return typeof window.chain3dofTypeset === "function" ||
      !!(window.MathJax && window.MathJax.typesetPromise);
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
    var seedBox = root.querySelector(".c3-seed"), use = root.querySelector(".c3-seed-use");
    if (!seedBox) return;
    seedBox.value = load().seed;
    function apply() {
      var state = load();
      state.seed = seedBox.value.trim();
      store(state);
      document.querySelectorAll(".c3-exercise").forEach(function (box) {
        if (box.c3seed) box.c3seed(state.seed);
      });
      var status = root.querySelector(".c3-seed-status");
      if (status) status.textContent = state.seed ? "numbers for \u201c" + state.seed + "\u201d" : "the book's numbers";
    }
    seedBox.addEventListener("change", apply);
    seedBox.addEventListener("keydown", function (event) {
      if (event.key === "Enter") { event.preventDefault(); apply(); }
    });
    if (use) use.addEventListener("click", apply);
  }

  /* Give a box the numbers of `seed` (or the book's, for none): its prompt, its data, a note.
     Returns the data the box now checks against. */
  function applySeed(box, base, seed) {
    var note = box.querySelector(".c3-seed-note"), prompt = box.querySelector(".c3-prompt");
    if (!base.personal) return base;
    if (box.c3bookPrompt === undefined) box.c3bookPrompt = prompt.innerHTML;
    var data = base, html = box.c3bookPrompt;
    note.hidden = !seed;
    if (seed && base.personal.computable && window.chain3dof && window.chain3dof.torques) {
      data = personalise(base, seed);
      html = data.prompt;
      note.textContent = say(base, "seed_yours", { seed: seed });
    } else if (seed) {
      note.textContent = say(base, "seed_book", { id: base.id, seed: seed });
    }
    prompt.setAttribute("data-seed", data.seed || "");
    if (prompt.innerHTML !== html) {
      if (window.MathJax && window.MathJax.typesetClear) window.MathJax.typesetClear([prompt]);
      prompt.innerHTML = html;
      typeset(prompt);
    }
    var solution = box.querySelector(".c3-solution");
    if (solution && !solution.hidden) { solution.innerHTML = solutionHtml(data); typeset(solution); }
    return data;
  }

  function init(box) {
    if (box.getAttribute("data-ready")) return;
    box.setAttribute("data-ready", "1");
    var base = JSON.parse(box.querySelector(".c3-data").textContent);
    var data = applySeed(box, base, load().seed);
    box.c3seed = function (seed) { data = applySeed(box, base, seed); };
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
        save(data.id, { status: result.status, answer: text, seed: data.seed || null });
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
        out.innerHTML = solutionHtml(data);           // built from the bank at build time
        out.hidden = false;
        reveal.hidden = true;
        typeset(out);
      });
    }
    progress(root);
  }

  /* What "Show the answer" shows: the value (numbers, choices) and the worked solution. */
  function solutionHtml(data) {
    return (data.solution ? "<p>" + data.solution + "</p>" : "") + (data.worked || "");
  }

  /* After an attempt, the answer and the worked solution may be asked for. */
  function offerSolution(box) {
    var reveal = box.querySelector(".c3-reveal");
    var out = box.querySelector(".c3-solution");
    if (reveal && out && out.hidden) reveal.hidden = false;
  }

  function initAll() {
    document.querySelectorAll(".c3-exercises").forEach(initRoot);
    document.querySelectorAll(".c3-exercise").forEach(init);
  }

  window.chain3dofExercises = { check: check, preview: preview, init: initAll, answersFile: answersFile,
    personalise: personalise, sha256hex: sha256hex, pick: pick };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", initAll);
  else initAll();
})();
