"""The theory, with CasADi: f and g_o symbolically (symbolic), Theorem 1's bounds (theorem, interval), verify, the beta sweep and the paper's noisy claims."""
