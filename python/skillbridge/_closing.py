"""What SkillbridgeEnv and SkillbridgeVecEnv share over their C++ core: close() and closed, a
`with` block that closes on leaving, and unwrapped (each is the innermost env itself)."""


class Closing:
    def close(self, **kwargs):
        """Closing twice is fine; anything else on a closed env raises."""
        self._core.close()

    @property
    def closed(self):
        return self._core.closed

    @property
    def unwrapped(self):
        return self

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False
