# CLI golden tests
