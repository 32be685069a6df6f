"""Published claims, one package per paper (claim id prefix = package name).

Each package's ``CLAIMS`` lists its claims in the paper's order; ``PAPERS`` is the
audit order.
"""
PAPERS = ["lzk", "th1", "th2", "th3"]
