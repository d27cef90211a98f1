"""The shipped stub (courier/__init__.pyi) says what the module has: the same
public names, the same parameters for every function, the same members for
every class (docs/contracts.md, "Python")."""
import ast
import inspect
import pathlib

import courier

STUB = pathlib.Path(courier.__file__).with_name("__init__.pyi")


def stub_tree():
    return ast.parse(STUB.read_text())


def parameters(args):
    """(kind, name, has default) for every parameter of an ast.arguments."""
    out = []
    positional = args.posonlyargs + args.args
    first_default = len(positional) - len(args.defaults)
    for i, a in enumerate(positional):
        out.append(("positional", a.arg, i >= first_default))
    if args.vararg:
        out.append(("var_positional", args.vararg.arg, False))
    for a, d in zip(args.kwonlyargs, args.kw_defaults):
        out.append(("keyword_only", a.arg, d is not None))
    if args.kwarg:
        out.append(("var_keyword", args.kwarg.arg, False))
    return out


KINDS = {
    inspect.Parameter.POSITIONAL_ONLY: "positional",
    inspect.Parameter.POSITIONAL_OR_KEYWORD: "positional",
    inspect.Parameter.VAR_POSITIONAL: "var_positional",
    inspect.Parameter.KEYWORD_ONLY: "keyword_only",
    inspect.Parameter.VAR_KEYWORD: "var_keyword",
}


def signature_of(function):
    return [(KINDS[p.kind], p.name, p.default is not inspect.Parameter.empty)
            for p in inspect.signature(function).parameters.values()]


def test_the_stub_is_shipped_beside_the_module():
    assert STUB.exists(), STUB
    assert STUB.with_name("py.typed").exists()


def test_the_stub_names_what_the_module_exports():
    tree = stub_tree()
    stubbed = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert stubbed == set(courier.__all__)
    public = {n for n in dir(courier) if not n.startswith("_")
              and not inspect.ismodule(getattr(courier, n))}
    assert public == set(courier.__all__)


def test_every_function_has_the_stubs_signature():
    for node in stub_tree().body:
        if isinstance(node, ast.FunctionDef):
            assert signature_of(getattr(courier, node.name)) == parameters(node.args), node.name


def test_every_class_has_the_stubs_members():
    for node in stub_tree().body:
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(courier, node.name)
        members = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        members |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        members.discard("__init__")
        own = {n for n in vars(cls) if not n.startswith("_")}
        if issubclass(cls, BaseException):
            own |= {"kind", "file", "line", "column"} & set(dir(cls))
        assert members == own, node.name
