"""Independent numpy implementation of the MFG discretisation (SPEC §5).

Usage: /usr/bin/python3 mfg_oracle.py IN.json OUT.json

IN.json (written by tests/power/oracle_test.cpp) holds cases; each has the
problem, the initial density m0 and the C++ solver's equilibrium tables. For
each case this script recomputes, with its own code:
  * the density from m0 under the C++ policy (FPK, zero-flux upwind),
  * the mean power p-bar it generates,
  * the best response (HJB backward, eq. 21) to the C++ iterate p-bar_in and
    its value u, and the best response to the density-generated p-bar,
and, for cases marked `solve`, its own fixed point by plain damped iteration
from p-bar = 0. OUT.json gets the largest differences per quantity.
"""
import json
import math
import sys

import numpy as np


def substeps(dt, de, p_max, nu):
    courant = dt * p_max / de + nu * nu * dt / (de * de)
    return math.ceil(courant - 1e-12) if courant > 1.0 + 1e-12 else 1


def fpk_step(m, p, dt, de, nu):
    # Downward flux through face z+1/2: advection of the upper node's mass plus diffusion.
    r = dt / de
    d = nu * nu * dt / (2.0 * de * de)
    flux = r * p[1:] * m[1:] + d * (m[1:] - m[:-1])
    out = m.copy()
    out[:-1] += flux
    out[1:] -= flux
    return out


def hjb_step(u, p, cost, dt, de, nu):
    d = nu * nu * dt / (2.0 * de * de)
    below = np.concatenate(([u[0]], u[:-1]))
    above = np.concatenate((u[1:], [u[-1]]))
    return u + dt * (cost - p * (u - below) / de) + d * (above - 2.0 * u + below)


class Problem:
    def __init__(self, spec):
        self.g = np.array(spec["link_gain"])
        self.gu = np.array(spec["mean_gain_uav"])
        self.gj = np.array(spec["mean_gain_jammer"])
        self.n_c = spec["population"]
        self.m_jam = spec["jammers"]
        self.dt = spec["step_duration"]
        self.sigma2 = spec["noise_power"]
        self.gamma = spec["sinr_threshold"]
        self.p_max = spec["p_max"]
        self.p_jam = spec["jammer_power"]
        self.aware = spec["jamming_aware"]
        self.e0 = spec["energy_max"]
        self.z = spec["energy_intervals"]
        self.nu = spec["energy_noise"]
        self.w1 = spec["omega1"]
        self.w2 = spec["omega2"]
        self.y = len(self.g)
        self.de = self.e0 / self.z
        self.steps = substeps(self.dt, self.de, self.p_max, self.nu)

    def interference(self, pbar):
        iu = max(self.n_c - 2, 0) * pbar * self.gu
        ij = self.m_jam * self.p_jam * self.gj
        return iu + (ij if self.aware else 0.0)

    def forward(self, m0, policy):
        m = np.zeros((self.y + 1, self.z + 1))
        m[0] = m0
        h = self.dt / self.steps
        for t in range(self.y):
            cur = m[t]
            for _ in range(self.steps):
                cur = fpk_step(cur, policy[t], h, self.de, self.nu)
            m[t + 1] = cur
        pbar = (policy * m[:-1]).sum(axis=1) * self.de
        return m, pbar

    def best_response(self, pbar):
        u = np.zeros((self.y + 1, self.z + 1))
        policy = np.zeros((self.y, self.z + 1))
        ue = np.zeros((self.y, self.z + 1))
        total = self.interference(pbar)
        h = self.dt / self.steps
        for t in range(self.y - 1, -1, -1):
            grad = np.zeros(self.z + 1)
            grad[1:] = (u[t + 1, 1:] - u[t + 1, :-1]) / self.de
            need = self.gamma * (total[t] + self.sigma2)
            g = self.g[t]
            p = np.clip(need / g + grad / (2.0 * self.w1 * g * g), 0.0, self.p_max)
            p[0] = 0.0
            cost = self.w1 * (p * g - need) ** 2 + self.w2 * total[t] ** 2
            cur = u[t + 1]
            for _ in range(self.steps):
                cur = hjb_step(cur, p, cost, h, self.de, self.nu)
            u[t] = cur
            policy[t] = p
            ue[t] = grad
        return policy, u, ue


def max_abs(a, b):
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))))


def check(case):
    pr = Problem(case["problem"])
    shape = (pr.y, pr.z + 1)
    m0 = np.array(case["m0"])
    policy = np.array(case["policy"]).reshape(shape)
    density = np.array(case["density"]).reshape((pr.y + 1, pr.z + 1))
    value = np.array(case["value"]).reshape((pr.y + 1, pr.z + 1))
    gradient = np.array(case["value_gradient"]).reshape(shape)
    pbar_in = np.array(case["mean_power_assumed"])
    pbar_out = np.array(case["mean_power"])

    m, pbar = pr.forward(m0, policy)
    br_in, u_in, ue_in = pr.best_response(pbar_in)
    br_out, _, _ = pr.best_response(pbar)
    u_scale = max(float(np.max(np.abs(value))), 1e-300)
    ue_scale = max(float(np.max(np.abs(gradient))), 1e-300)
    result = {
        "substeps": pr.steps,
        "density": max_abs(m, density),
        "mass": float(np.max(np.abs(m.sum(axis=1) * pr.de - 1.0))),
        "min_density": float(m.min()),
        "mean_power": max_abs(pbar, pbar_out),
        "value_relative": max_abs(u_in, value) / u_scale,
        "value_gradient_relative": max_abs(ue_in, gradient) / ue_scale,
        # the C++ policy is a best response to the mean field it generates
        "policy_vs_best_response": max_abs(br_out, policy),
    }
    if case.get("solve", False):
        x = np.zeros(pr.y)
        for iteration in range(20000):
            br, _, _ = pr.best_response(x)
            _, fx = pr.forward(m0, br)
            if np.max(np.abs(fx - x)) < 1e-14:
                break
            x = x + 0.5 * (fx - x)
        br, _, _ = pr.best_response(x)
        result["own_fixed_point_iterations"] = iteration + 1
        result["own_fixed_point_policy"] = max_abs(br, policy)
    return result


def main(path_in, path_out):
    with open(path_in) as handle:
        cases = json.load(handle)["cases"]
    out = {"cases": {case["name"]: check(case) for case in cases}}
    with open(path_out, "w") as handle:
        json.dump(out, handle, indent=2)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
