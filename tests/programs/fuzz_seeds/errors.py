def helper(d):
    return d['missing']
def main():
    x = None
    try:
        x.extend([1])
    except AttributeError as e:
        print(e)
    return helper({})
