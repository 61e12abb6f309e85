# task: visual_manipulation
# expect: line 4: SandboxError: access to '__class__' is not allowed
def main():
    base = ().__class__
    return base
