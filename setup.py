"""The one thing pyproject.toml cannot say: the compiled batch kernel, an extension module
built from the generated C source (chain3dof_cli/generated_kernel.c, `make generate`)."""

from setuptools import Extension, setup

setup(ext_modules=[Extension("chain3dof_cli.kernels._compiled", ["chain3dof_cli/kernels/generated.c"],
                             extra_compile_args=["-O3", "-fopenmp-simd"])])
