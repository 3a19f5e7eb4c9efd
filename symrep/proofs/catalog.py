"""Every proof obligation symrep knows, gathered from the provider modules.

Model-based providers are keyed by model kind and take a model reference (shipped name or TOML
path); standalone providers prove claims of a paper that need no model file.
"""

import importlib

from symrep.models.loading import load_model

# kind -> module exposing ``obligations(model_ref)``
MODEL_PROVIDERS = {
    "serial_chain": "symrep.proofs.serial_chain",
    "nonlinear_class": "symrep.proofs.seed002_model",
    "motion_simulator": "symrep.proofs.motion_simulator",
    "platform_mechanism": "symrep.proofs.platform_mechanism",
}
# shipped models checked by ``symrep check`` with no --model
DEFAULT_MODELS = ["scara", "seed002_pendulum", "motion_simulator"]
# modules exposing ``obligations()``
STANDALONE_PROVIDERS = ["symrep.proofs.seed002", "symrep.proofs.hinf_pid", "symrep.proofs.seed000"]


def obligations_for_model(model_ref):
    """Obligations of one model, chosen by its kind."""
    module = MODEL_PROVIDERS.get(load_model(model_ref).kind)
    if module is None:
        return []
    return importlib.import_module(module).obligations(model_ref)


def all_obligations(models=None):
    """Obligations for ``models`` (default: every shipped model plus every standalone provider)."""
    result = []
    for model_ref in (models or DEFAULT_MODELS):
        result.extend(obligations_for_model(model_ref))
    if models is None:
        for module in STANDALONE_PROVIDERS:
            result.extend(importlib.import_module(module).obligations())
    return result
