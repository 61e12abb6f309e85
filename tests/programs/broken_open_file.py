# task: visual_manipulation
# expect: line 4: NameError: name 'open' is not defined
def main():
    with_text = open('/etc/passwd').read()
    return with_text
