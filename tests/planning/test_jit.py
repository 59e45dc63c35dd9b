"""planning._jit: numba kernels compiled on the first call of their module, numba imported then.

The compiled kernels' results are checked where they are used (test_exact_costs, test_reachable,
test_uniform, routes/test_few); here: the stand-ins, their replacement, and which imports load
numba (in a fresh interpreter).
"""

from __future__ import annotations

import subprocess
import sys
import threading

import numpy as np
import pytest

from planning._jit import LazyKernel, compile_kernels, njit

SOURCE = '''
import numpy as np
from planning._jit import njit

@njit(cache=False)
def inner(x):
    return 2 * x

@njit(cache=False)
def outer(xs):  # calls the other kernel from compiled code
    total = 0
    for x in xs:
        total += inner(x)
    return total

def python_caller(xs):
    return outer(xs)
'''


def _module() -> dict:
    namespace: dict = {"__name__": "kernels_under_test"}
    exec(compile(SOURCE, "<kernels under test>", "exec"), namespace)
    return namespace


def test_the_first_call_compiles_every_kernel_of_the_module() -> None:
    numba = pytest.importorskip("numba")
    ns = _module()
    assert isinstance(ns["inner"], LazyKernel) and isinstance(ns["outer"], LazyKernel)
    assert "compiled on first use" in repr(ns["outer"])
    assert ns["python_caller"](np.arange(5)) == 20
    dispatcher = numba.core.registry.CPUDispatcher
    assert isinstance(ns["inner"], dispatcher) and isinstance(ns["outer"], dispatcher)
    assert ns["outer"].py_func is ns["python_caller"].__globals__["outer"].py_func
    assert compile_kernels(ns)["inner"] is ns["inner"]  # compiled once
    assert ns["python_caller"](np.arange(3)) == 6


def test_a_stand_in_kept_elsewhere_still_calls_the_compiled_kernel() -> None:
    ns = _module()
    kept = ns["inner"]
    assert kept(21) == 42 and ns["inner"](1) == 2 and ns["inner"] is not kept
    assert kept.__wrapped__.__name__ == "inner" and kept.options == {"cache": False}


def test_a_kernel_imported_from_another_module_is_compiled_where_it_is_called() -> None:
    home = _module()
    user: dict = {"__name__": "user_of_kernels", "inner": home["inner"], "njit": njit}
    exec(compile("@njit(cache=False)\ndef triple(x):\n    return inner(x) + x\n", "<user>",
                 "exec"), user)
    assert user["triple"](5) == 15 and not isinstance(user["inner"], LazyKernel)
    assert isinstance(home["inner"], LazyKernel)  # its own module is compiled on its first call
    assert home["python_caller"](np.arange(2)) == 2


def test_threads_calling_first_compile_once() -> None:
    ns = _module()
    out: list[int] = []
    threads = [threading.Thread(target=lambda: out.append(ns["python_caller"](np.arange(4))))
               for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == [12] * 4 and not isinstance(ns["outer"], LazyKernel)


def test_a_decorated_plain_function_keeps_its_name_and_doc() -> None:
    @njit(cache=False)
    def double(x):
        """Twice x."""
        return 2 * x

    assert (double.__name__, double.__doc__) == ("double", "Twice x.")


def _imports_numba(code: str) -> bool:
    probe = f"import sys\n{code}\nprint('numba' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=False, timeout=300)
    assert out.returncode == 0, out.stderr
    return out.stdout.split()[-1] == "True"


def test_importing_the_modules_with_kernels_does_not_import_numba() -> None:
    assert not _imports_numba("import planning.lattice.exact_costs, planning.lattice.reachable, "
                              "planning.lattice.uniform, planning.routes.few, "
                              "planning.search.backbone")


def test_a_study_imports_and_runs_without_numba() -> None:
    # its workers (spawned processes) import planning.study and run cells: no kernel is needed
    assert not _imports_numba("from planning import Study\n"
                              "Study(maps=['map03'], methods=['pso'], runs=1, budget=20).run()")
