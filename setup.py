"""The one thing pyproject.toml cannot say: the compiled batch kernel, an extension module
built from the generated C source (chain3dof_cli/kernels/generated.c, `make generate`).

The extension is optional: without a C compiler (or without the Python headers) setuptools
warns, skips it and the installation still succeeds; ``chain3dof_cli.numerics`` then runs the
same generated arithmetic with numpy (``chain3dof_cli.numerics.KERNEL`` says which ran).
"""

from setuptools import Extension, setup

setup(ext_modules=[Extension("chain3dof_cli.kernels._compiled", ["chain3dof_cli/kernels/generated.c"],
                             extra_compile_args=["-O3", "-fopenmp-simd"], optional=True)])
