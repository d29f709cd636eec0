/**
 * The worksheet's Wall2D and Ball2D as Ricochet supplies them to an exercise whose script uses
 * them without being them: IsCollidingWith gets a Wall2D whose Start() has run, and Table2D gets
 * a Ball2D and a Wall2D. They are compiled from this C# with the student's script, so they follow
 * the same float rules. They give away no exercise's answer: each is used only by an exercise on
 * another script (a script that declares its own Wall2D or Ball2D uses its own).
 */
export const BUILTIN_SOURCES: Readonly<Record<'Wall2D' | 'Ball2D', string>> = {
  Wall2D: `public class Wall2D : MonoBehaviour
{
    public Transform top;
    public Transform bottom;
    public Vector2 wallVec;
    public Vector2 center;
    public Vector2 normalVec;

    void Start()
    {
        wallVec = top.position - bottom.position;
        center = (top.position + bottom.position) / 2;
        normalVec = Vector2.Perpendicular(wallVec).normalized;
    }
}
`,
  Ball2D: `public class Ball2D : MonoBehaviour
{
    public float Radius = 0.5f;
    public Vector2 Velocity;

    public bool IsCollidingWith(Wall2D other)
    {
        Vector2 p = transform.position;
        Vector2 b = other.bottom.position;
        float t = Mathf.Clamp01(Vector2.Dot(p - b, other.wallVec) / other.wallVec.sqrMagnitude);
        Vector2 closest = b + t * other.wallVec;
        return Vector2.Distance(p, closest) <= Radius;
    }
}
`,
};
